taugait_checkpoint: 1
generation: 79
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

rng: 10015440780392995845 14248009029222667753 16022924041405835019 12132719846380162676 7127325213307295930 6425849088578834678 10016960790046586899 1660359457603019485 17710392734453424677 16496628674533343092 10401835639462891535 16421437156057388253 6319367660165046725 7985753806305723569 16048309945652932134 1253318092961026467 5836505514132544098 11820099060459848320 2186746445402678456 3337619767969033345 485957341380242991 13559201165889364708 1257043859476581828 2187129899339527840 13526078442532646667 257267350248514927 4241077450597863055 9711772425727673273 11720547286475308130 17868741087310599487 12090223552889066155 15918582147350884244 10004055435547771041 8424434077806034097 4344661261509591336 16397717557459467663 14329598084604708522 12702523128562867897 11453034602042627508 8956590369354764888 10927145759667954776 11549369877739836905 13707652148069230844 9185484778884799074 13072103671482216389 12445209657891363342 11450191484485560884 11040216685723336007 17754418359544013158 525637133547596192 5707210869431024468 4936816433724607406 15306707756287226613 7320505436801345759 8621053208246735353 8171088887003875569 2668361153052634610 45913576833469092 12504990143645618143 4444419055904775677 4815538603918869082 17953421055528629851 3144360893583449911 18355368378663667573 10197400267227671323 1264031842541340932 10261679952634353247 17315624243909958663 3088825463574630869 11221566284658383819 8573592788809484805 5594825924463039258 2105616476228809926 3864657639972822548 18439275736777410277 441011499174748281 6722452328505428510 10838595607400695487 11340456551391554226 6881781650689961363 12328886911721708580 15417850033679121137 6936873259456012082 1705095897301973648 6994097201766077090 3860996696901244656 846983344706506540 423734619995948423 11551351660430370852 9303768664290273639 5947448301884815516 9068608519368796071 12658643625665192823 13034062768891292898 14781867828109531896 1948961510362283356 11526982931726236701 17489260659035341091 12429908964325936707 13975984364995507101 9988132057226210286 7673498941496935327 7008276214714170783 16357166143502454295 11401934921807583534 14619194002569813238 12130930508687644476 5501751001659541504 2980316371708478906 8932252814479238688 7996905816008379147 1392385301606974707 12608220501109447732 17420098164296252937 8629273891162032551 9378273594275279405 15550655816098795087 3706330570358068722 3720758906931445450 673799576373609966 15571740491384550567 15988446920411131673 1094871921065299923 2223682208725568495 10269803184064565532 10622229781421613212 14557235120119457191 4007371157969073648 12228365246164314802 13094049432848250224 10182087668138495372 2103832867796724086 9349846910432995787 5811992529799415526 18058498808613865453 10141435102657083578 7370407140676496350 5769264476343894061 15423874693288527615 5268496900484848872 9141702701755722008 9260370910057954598 16413255133791096613 10232909465592797173 12815676929089117867 14542893131961465729 14975282187765933272 1431610590649734510 12029255593923520514 16240878903889433491 10188867028895850893 15114124587879353604 12854255198016978035 3709053628841781776 485965618795324349 13747083100808068272 14815080178944065424 5240940080953402690 10934698370089877980 13299985609267542741 13083279846395615081 16544796053089537735 13586506053660564216 8152924510320673033 2612637224928204475 14389549906718449705 8721768566517180836 11059612075161843307 16870540913658688852 17907911888194359802 16589463490148164874 17191281714411511201 1310953955355363509 6465115234476772478 15766615895960844026 11277106093398201289 16094662575723859904 17438229234578546541 7216146877999456822 16532952076422726415 13040447927259968949 9787386854327979015 16724377599692807933 223147597080510535 5254890413174123384 4853198163509298393 3444169435412422852 8425727466926066899 4668525218136325752 8523099279360501544 17761397319895521097 11990315620415847245 12912627712378762870 4471971065131647399 1091538291440222625 7528289458221682200 16956020164922812560 4752268177826932503 2126183539752339793 15442425436040726655 9878684009547950907 10167394167493777328 5307273007890990443 2731462293267106574 6967444045051744912 8825386617453860212 3649965876528279368 16166646330706998721 13839608972562202261 15751005573477478278 1121688444162990888 7051302848286297328 3052770049205601974 15106531237443594124 5972837513053062165 5207317480902897096 6979281822460722981 12029045306152376476 10885547270612395584 11610586212438432340 14190397445823909128 6345089207167735486 4857820673639079610 15788510684117892183 17619994863627770114 17432249487545272587 16210349600942872416 3857655351551953137 16117104188561276716 8871654789080825453 10389899787356077077 7754536913252403499 8368858273901736702 5725568240038723261 9200628035847957282 6621696927073238869 16144649303419598752 2104296692860749752 12496316375836226238 8218052618308700182 13255100441644563886 1013967099395757886 13042617707278904651 2725284205500798401 81205388306349429 10061047113911939034 16753908256012531380 239339452161340569 7353669689957824867 4601466407723405494 15686413264385414038 2545464834718252437 12306842958739783533 7494776989464041811 16335025860643540944 4907207131977946338 11371660177303427498 1924389398589209333 8316676975914203527 13316735306571962639 8987695088213357675 1597979150409786159 3114191204677464881 73307428065691378 1603147406194753443 5029100475693315577 14086440661570355801 8548632780573168803 10263956250604789788 3464519854017317413 9659509463452922371 13985674924708593099 9640552439645455491 17942153803019927879 12779476067326589140 3697848563677042344 2157115047906133445 14404030128528134540 5093543264798037809 14023258499334993887 15750262276861876464 12925652547652843339 13555611762306538569 10482953747571171647 2875298562571926373 12618025068762518676 2453679772752611654 5085558665044854958 2425349663143832887 14860938712533491209 10300129232253608 11444462465071716740 10318175114091309981 5110039644098349595 18095103032600622888 6965863450710230450 11555661693933056978 11542403721421726442 4294203679167653648 17565677715547195251 18125924908477821317 448428871821798809 3477062661629274194 5028509749264920475 10120201659455950137 15242908382331807462 16194827510525677546 8589612314253030222 17185483517831779348 16067682793964769542 10198150771925031759 7717301233109838683 56
next_genome_id: 8000
next_species_id: 157
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 12, 26], [9, 5, 21], [10, 8, 23], [11, 7, 25], [12, 5, 27], [13, 8, 29]]
  splits: [[0, 7, 11], [1, 5, 9], [2, 8, 13], [4, 5, 12], [4, 8, 10]]
genomes:
  - id: 7900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.945022614389963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0726859508891657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.717257133019611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9424290015407051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5931923638886136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49249538452857194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6158821826067982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2978566514632974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6405809079467781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3761186065462556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7495488210330936, enabled: true}
  - id: 7902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38742804167972084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5912004215934554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6435055869685052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24943996988350353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9596963695059646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03829588611979351, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06878621269970764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1918657326998476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12718029815968573, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9109336310845881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7047663998209888, enabled: true}
  - id: 7903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2897888529566397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21200997542075878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.789066390115406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8553191786244755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8763804703817522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2621024352163866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13736553421235992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4257413881000888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.98503993892206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.831487855952328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.835736765140777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08960587795803021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7996829325219588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9994214093135982, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7688612469255153, enabled: true}
  - id: 7904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5731803540660091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2939551771895339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5542157967676395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4755757234247042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3977033535664409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9582233895609406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18372324914414118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6093787277741856, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2088821960173706, enabled: true}
  - id: 7905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3963259045557932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26990700241128496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4872815907150332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1889192430798152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3981821943226787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7726484066267574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1612729474802808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.885764067759774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3977071782266745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8636494795030625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7495488210330936, enabled: true}
  - id: 7906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6275545906084545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7068715441325208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.024413736277772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3686966729415657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11518389117783617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3303515525653182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0161628365458653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.749105788222956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2730938088026738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0916901152428764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2310595536883062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2451207038895427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6462791027960284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39015691814851505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.224940723367375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6654724219445292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33940363081626945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6765197588287702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000735039327552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47739025899638826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1902312719263086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08299845915914829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5047452116701612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3076897350919513, enabled: true}
  - id: 7908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14849969093304094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23918746162234142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0044703296009723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.72410603752596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7662804329086401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6489245557031997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7476185973394291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27836684542520496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.092076344074722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9247976646350751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4044572531069484, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.514197396166901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21200997542075878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0594641311671353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8763804703817522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4983175861907125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12079432410430319, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.513567951726191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.61896367283335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2153298077212722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.835736765140777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08960587795803021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.458036543544417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2897888529566397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6680855063502242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8137490034443706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6629741539191754, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.789066390115406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8553191786244755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8763804703817522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2972990427727726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33707821663109144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40853530305601415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8699965160563775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6987784407840989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3251087655463577, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5025023018306225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3422515460849276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8200448566516356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1730133710538201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31045263721889715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5120935387611043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8318372045439271, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.61896367283335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7264239168242308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.520812568358132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.583393452430856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1413925228171022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5033822168707616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2957548663379002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36909872378341285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8137490034443706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120118827569277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0236771151995776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8327378226276183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7378158903137688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016772311975393264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31152030600312614, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12315908828358413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5025023018306225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3422515460849276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0759950440031556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5275275633508769, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.258910149449366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4755757234247042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1291764097724954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2089381640153176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.777143428863429, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.158263150272857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4398106561506486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.101013407663163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295570745639435, enabled: true}
  - id: 7914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1293191560826483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0888295613586196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4650151297683767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.96809344782467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3303515525653182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0161628365458653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2740086586959707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.947152551974377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7392537558546686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49267864696122, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3212327573182265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8334425756981138, enabled: true}
  - id: 7915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3374463836386066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14672395979132052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26990700241128496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9529012748882062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02042292379976851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6898595815086452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7726484066267574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1612729474802808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0141300860522375, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6703267514525351, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9207527285467529, enabled: true}
  - id: 7916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.314464705892305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2939551771895339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7573152062260302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3218305302458917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9424290015407051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9230568429843653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5859179413273587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3748399180756935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.659384276612909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7569938502998212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.545355262593576, enabled: true}
  - id: 7917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5094901015596461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9210930391792049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1177546054699439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.568356926036275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6576085170786516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9062773631047027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19825632998059706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3261070847155424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43802662029662137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8797046053175719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17626103395998274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.250714244619962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05349774786517847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8543848203786916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27444332160656404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0615054772775188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4942802887957291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.642492005839827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5173060281009918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5526978454196274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49096555470653613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3715026235498526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25297953018949415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9095840988723913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.03240195498748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2206666754817403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6907433677237834, enabled: true}
  - id: 7920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.746766985719888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5484603823459597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15681838748292293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.430115173641227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5722833000922574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1034539646651418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4796489616544409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6046613942154668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.361180331201926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6501966701026052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.249690110651195, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8195551289659087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6836029951184575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3501254726918401, enabled: true}
  - id: 7921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0888295613586196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5598341508656215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7238667569110657, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.895636607403426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5399440492862035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8958640239653848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09693812959958659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1631383261753205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5204519402335204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6489657982321804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.72410603752596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12489135610297802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13736553421235992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9229531976274812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3892558535387116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7756251587412943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09547609912093646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.117175433783093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8021417578578387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35872865951298494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2159586155239886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0888295613586196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0879745145270261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.945022614389963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.727021303614797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3234031913858217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.947152551974377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5122441097779268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2766016844475123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6405809079467781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8470876797439053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6275545906084545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7615098827716807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.931572033733053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11518389117783617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3303515525653182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026886895693056356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5455448436142465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.476739193881588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2310595536883062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.515629520909591, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5481762590543553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3951608482825046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6462791027960284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2897888529566397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0832693164287477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21200997542075878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7174922881023515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6854492394939182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04070215571863561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17873110877011755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.947152551974377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8654704649061782, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6987784407840989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.458036543544417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9994214093135982, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6536303328588338, enabled: true}
  - id: 7926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771396958221326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8797046053175719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15116078298045077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7229931411922679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1567757258628668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41627875456380553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7741113858228788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7022698955992639, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8248553654284597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.323929328409263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.137921303511179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2144080257925387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.700255830316986, enabled: true}
  - id: 7927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9067299170442613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14672395979132052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26990700241128496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20456831550689497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7919072271599431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.680228252801967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.306836567406451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02855517667424201, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6608799707335882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3977071782266745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05783569024627938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8696206889506438, enabled: true}
  - id: 7928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5992370543384322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39015691814851505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2374185249242173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7018858739679849, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6454210779880774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9455382514187085, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7378158903137688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07609787690187744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.224252441442247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08335533693566077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31933308952573225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9210930391792049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6304980984652604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3665428528552073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2874992349414539, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29757881556208665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2228749002982227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.901047099823766, enabled: true}
  - id: 7930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36956461344085745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07770074006581193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2452794716109876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7726484066267574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8446474997835302, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1059803076207921, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1612729474802808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2978566514632974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6405809079467781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4105019891135604, enabled: true}
  - id: 7931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7843479613802193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5547348894359305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.879645269061566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5624545243113528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1039220706218642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1661411550811645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6391178499333843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34028044184239037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6726855132348428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.843563086918674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3422515460849276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3552057344037003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.591142501489994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8366595344513885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2815301724478133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29819419316270557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0711713543354078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7962373747818832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6225082222380692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1756791511063196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3220807883720163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9843935556082701, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.304665938935049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.070308186672302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13736553421235992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9955942977034997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3779519837595235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.117175433783093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4565447974436196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5796025878648337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 7934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3672765210439746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16622832208349736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.642492005839827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0749246960977272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0754865952211436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7940200546220075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.29861224935022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4662152645287183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9559340179405834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2935834183513557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5571171596239473, enabled: true}
  - id: 7935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.068117185005668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5035464756398161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7400021937871721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33940363081626945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2621024352163866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13736553421235992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.117175433783093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8504628184041265, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7996829325219588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35872865951298494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 7936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2897888529566397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07595449119853194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.642492005839827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21200997542075878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.789066390115406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.005142804207109775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8763804703817522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.904606781616765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0691302544080428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17873110877011755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.98503993892206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6987784407840989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2705861294127696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.458036543544417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29352655228174196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45421552475535804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5432729514536656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.879645269061566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.701846990152493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1039220706218642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8030989503275876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3977033535664409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2238161389278153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2089230347707215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07159695416636261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9582233895609406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023875575689546485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0690248576221195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2088821960173706, enabled: true}
  - id: 7938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9210930391792049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4785204460360798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.568356926036275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6576085170786516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.579487460230572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6818245181847379, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7376989920923673, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2790485036967236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4908725947102013, enabled: true}
  - id: 7939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.764582488274835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5811145348438148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7782716999655056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4437743721618878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9337915161895455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8870856599144741, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8169478934114193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1207337904345076, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5967156891666949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7495488210330936, enabled: true}
  - id: 7940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5364126580727657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6711319809964023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6392323110487121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.568356926036275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.011195402753573808, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2902072619989071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2790485036967236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9348564332374079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5962824466879224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5261068865258955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1730133710538201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.945022614389963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7331936854179832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1034539646651418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8714774097984044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3234031913858217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7306980307469324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1104910631725378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4215031062674304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6405809079467781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771396958221326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6114432291919012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2026791749024892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37980126159285144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.3294951525270284, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.630962932114373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6548797367991798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6510075676850312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.79316014251514, enabled: true}
  - id: 7943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2652651856794144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7491044643044402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4070473689669338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8553191786244755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8763804703817522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9087971653297269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04070215571863561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8608077619875067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3313210244035324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6987784407840989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.03240195498748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.458036543544417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6223929774401327, enabled: true}
  - id: 7944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.746766985719888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38146583264777484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8797046053175719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6691210758507349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.430115173641227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0886529785775902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8869868610735607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9906514447502577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1612729474802808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3977071782266745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8636494795030625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8696206889506438, enabled: true}
  - id: 7945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4032605887724876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.430115173641227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5526978454196274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28098585062045384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.345221995197429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37747011562633914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11257530610757929, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8850930406178876, enabled: true}
  - id: 7946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3552057344037003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.96547627189742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.642492005839827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0824644025699866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08557016639468407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3977033535664409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5441527542976109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2238161389278153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9061286319335475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35149094770895406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9582233895609406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18372324914414118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33330809264457173, enabled: true}
  - id: 7947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.304665938935049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4759170644926445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.430115173641227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7643398584950523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2621024352163866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13736553421235992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7511809194907496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8235594721921835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1998026777111412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2984195797884728, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4932659799105141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8580445499020097, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 7948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.746766985719888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37036795803823075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7393452274220371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5403055408525992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35823940403097954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.250714244619962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6952064048506488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.137921303511179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0615054772775188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6275545906084545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8172563845327542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8888933215353876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.456512859641622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8357664837674488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6560444723613506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7612707583498283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5968909994602987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01769919991357563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5930799418209952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.02408744174162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33940363081626945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6765197588287702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0436152706098396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.61896367283335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1104910631725378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6255777316714246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460984888985079, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06973837733465826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9171329326317325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3149268085222239, enabled: true}
  - id: 7951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3552057344037003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14672395979132052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09457104280105488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014823284208214882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2783305181611443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3739094143440775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14343664542029622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0064796378555856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8762280717776141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3220807883720163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.020423353034603, enabled: true}
  - id: 7952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6765197588287702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.616640231688543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.568356926036275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06212064237457737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2790485036967236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.733634849164979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4273566594333493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.781209789773319, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5526978454196274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2026791749024892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.36483373691558263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3194262954739457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4932659799105141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.816572460205444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20389608252710323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0888295613586196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9558613028519305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6719099444138721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9394436833903602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.694144188178654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12975996291353364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2577538341407128, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.023848202132572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27444332160656404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2549376683969116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3022275598793307, enabled: true}
  - id: 7955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7233917026053163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.070308186672302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5416757310292433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.568356926036275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0147142377659473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8481014690739493, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5903042966435506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6563880565899791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4932659799105141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2790485036967236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35872865951298494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 7956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5671902092230364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4273566594333493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7809857165363677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2026791749024892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2201123705201953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4591786269962383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39847503528575184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7666414741255725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32345212891642944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7219315602774896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9087971653297269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7912280407097477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17873110877011755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.221543327914981, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3526678798082145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.458036543544417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.933351583774173, enabled: true}
  - id: 7958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8307379312347332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1160878252743485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1707348864955165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15116078298045077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4939450116910009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4851662086196778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8204190728614027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.881904845643652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.36483373691558263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.475793318668466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7029595037025331, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2634098912592546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2144080257925387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32537083826668844, enabled: true}
  - id: 7959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6016449574395925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6435055869685052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.853298954819549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.752973727118594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08664782545705507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1311639830972857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8802856602544251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2978566514632974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6405809079467781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7917287561935185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9379615686299276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09759129629749996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5862948173241903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8340003699266904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.568356926036275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6576085170786516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7877980733571079, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3091465406304352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1794832911176627, enabled: true}
  - id: 7961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6760620729319586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8137490034443706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11368129368468505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33940363081626945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6765197588287702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2456331725784646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.61896367283335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3602459233396912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5025023018306225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.304665938935049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7400021937871721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2621024352163866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13736553421235992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5152413694856411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7304891649634201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1157733289018268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0615054772775188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 7963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14672395979132052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26990700241128496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3969531783112022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9424290015407051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8085634808897026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7568216297418648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3977071782266745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6251402947257609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8696206889506438, enabled: true}
  - id: 7964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3048281713057084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23679538480252538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33940363081626945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11406134958786374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35846282996244994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0547282930136923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1031207969982977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.145090111215994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6345889854857167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9909217667598123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4754337062948633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3977071782266745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3609018621450062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8696206889506438, enabled: true}
  - id: 7965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.024413736277772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11518389117783617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7630833704587265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.043201710675355096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.58983530443977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.476739193881588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16154945596186326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3720468369489778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7500919460430979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6462791027960284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26585211887583343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26990700241128496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1815471617943043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7906219053827597, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4504714993566612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2578048415910614, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5033822168707616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8395267849063414, enabled: true}
  - id: 7967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6685094171982173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6504579366969474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.879645269061566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.763259713385775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1039220706218642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9083968384333012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3977033535664409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2238161389278153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2705554811080496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9347707015225394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7209791630321134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0690248576221195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6727752526229374, enabled: true}
  - id: 7968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771396958221326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15116078298045077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4273566594333493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4252318569282928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7809857165363677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2026791749024892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7741113858228788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8486515404682375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.368774497774241, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.36483373691558263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3194262954739457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.613395439822269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1639750618598557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2144080257925387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30218089385755204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9689259380221893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8166882439891979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22192912639146356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9424290015407051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5752844230146947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.775980044048217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4022444219497047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.538135210740161, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24852298794833064, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8636494795030625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1730133710538201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33940363081626945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6765197588287702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0971743683773107, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.61896367283335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.169998544283566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6026997723511323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2570578405288122, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06973837733465826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3076897350919513, enabled: true}
  - id: 7971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1657776966365572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21200997542075878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3757771110299633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4546025522478412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6765197588287702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5330147547949248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7141065303631559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4164377806468584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3616302033093872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7499570576229955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2432093258284076, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.458036543544417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9994214093135982, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3076897350919513, enabled: true}
  - id: 7972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4539131211738572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2740086586959707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.476739193881588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2310595536883062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4710915552317438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2549376683969116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.342419874885045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8137490034443706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.945022614389963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9743034183818928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2972990427727726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4000051443809928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2177633847257863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21311018659201753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5025023018306225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3422515460849276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15116078298045077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9332505064417265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3073734012146332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4437743721618878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7741113858228788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.048473478494379, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6158821826067982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3194262954739457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.217396914615475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6405809079467781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2542089758099604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6945973561973466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3346533341385616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.740186667319674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4512708372828427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1034539646651418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8354034906012737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.349883398969142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.152732515400973, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1104910631725378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6405809079467781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3826064026639233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23918746162234142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0044703296009723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.72410603752596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7589341365337627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44073103345418774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7981947126426143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6046706637158443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9229531976274812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8528481090354418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12061888190131265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0030593393002945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.139971647427871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.047316576316976416, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.124253845298227, enabled: true}
  - id: 7977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6275545906084545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39015691814851505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.825423208117222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1560070251440913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.408927877196152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8327378226276183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7069977011700186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.802035141008796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9028184609896726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33479435034707805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1149808009416693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2440319511098092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8241554819826167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.137615739804015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120118827569277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28618648521431056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.121729526454731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.088080689165143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3646242034067435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016772311975393264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32023077780182785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5025023018306225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6156917047377095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4934278148299712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1034682978863293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.690903819453363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2939551771895339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7838811555100973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.010300519920467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4755757234247042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06609966365384767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7429624279196996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5296929492340068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.747267845096329, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4398106561506486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.609025371836648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32570287189512237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.618436549605739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0451064936578405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30882486067438814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7338958164948198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1775191089229431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3715026235498526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.03240195498748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.110305608226472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8137490034443706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8549622706903048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18797890787904903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0808871794404421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2972990427727726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.730978773689611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4000051443809928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.139028820280857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6534022832648089, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016772311975393264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1593066620203363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6726855132348428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0048441160433557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5025023018306225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6351434296737244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07442294387395142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11518389117783617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1161011696295913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3234031913858217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25369094808480797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9511613083001285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08249173716851299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.041741478141387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9606519322925289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3010617959659463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.870894338725302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2737791872079516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6260774994582439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3875150560829135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03404612965751222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.03240195498748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.535947575928204, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19064366814164246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6702483505211523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.430115173641227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4766823960519605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2972990427727726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7967320399569862, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9173921171422943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3327705569413286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.030761820833429487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.239275703687227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1730133710538201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7018858739679849, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44399005652164075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6999978881564548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8327378226276183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1514318487170725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1104910631725378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07609787690187744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5047452116701612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0279272088350027, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16622832208349736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.642492005839827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33940363081626945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6704143086998203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.551145303407882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.028660732918372, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1104910631725378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03683606357295821, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16696346161147055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3053316600802487, enabled: true}
  - id: 7988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9750116482080535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23918746162234142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0044703296009723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3329582534447139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.420905904918257, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7702838915637775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00628805378942715, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6726855132348428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5025023018306225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3422515460849276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2137770001311013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32090497666300355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.568356926036275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6576085170786516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9451576565170736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3977071782266745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6871829240024935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6275545906084545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7068715441325208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0032276537664426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2939551771895339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.945022614389963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3303515525653182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37688266132863624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9424290015407051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1359313689630741, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.476739193881588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0065404889025436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.746766985719888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8689935182204378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.879645269061566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1369601423325806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6665783621339693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2238161389278153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.250714244619962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.867197490085748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07159695416636261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.137921303511179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0615054772775188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.675143428377139, enabled: true}
  - id: 7992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.109405690196475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8549622706903048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1039220706218642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0808871794404421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3977033535664409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3571388251062905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016772311975393264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7174993638797322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9582233895609406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1131045418488104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.251890767836446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1710265057786835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771396958221326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14672395979132052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.809523728722903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15116078298045077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4273566594333493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0971325473041298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5510261304479926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9424290015407051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3099109310503385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1612729474802808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8062753932759745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8636494795030625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6868021839546854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8150117936641337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9424290015407051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6869131816203365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3977071782266745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5033822168707616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5204519402335204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23918746162234142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0044703296009723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6085801408313796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.72410603752596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6597559836026465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8548297427455795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9229531976274812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4593384479402083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9100312533942965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1405714823815351, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2659445945370607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1320146519218096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8562426853266653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9836120180518995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5495356086296965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9123306778437428, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46734945315631005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8525237070595693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0969626910147956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35872865951298494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9133286252806856, enabled: true}
  - id: 7997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8137490034443706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8549622706903048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120118827569277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0808871794404421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2972990427727726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4000051443809928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016772311975393264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6726855132348428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5025023018306225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8530738772568687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9628943548778471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4112363411733921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0044703296009723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15554195471686638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6892290916204113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7584714030330608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5295371184862916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6566023019624899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9229531976274812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0206937279956754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3117692295647334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11808177896373329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4873848439451194, enabled: true}
  - id: 7999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4860651597565964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.879645269061566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5542157967676395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1039220706218642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4957906756539586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3977033535664409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46258859416035897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1739579310696682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.285839215681563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.94005991373779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
species:
  - id: 1
    best_fitness: 1.0124278957322732
    last_improved: 73
    created: 0
    members: [7900, 7901, 7902, 7903, 7904, 7905, 7906, 7907, 7908, 7909, 7910, 7912, 7913, 7914, 7915, 7916, 7917, 7918, 7919, 7920, 7921, 7925, 7926, 7927, 7930, 7931, 7932, 7933, 7934, 7935, 7936, 7937, 7938, 7939, 7940, 7942, 7943, 7945, 7946, 7947, 7948, 7949, 7951, 7952, 7953, 7954, 7956, 7957, 7958, 7959, 7960, 7961, 7962, 7965, 7967, 7968, 7969, 7972, 7973, 7974, 7975, 7977, 7978, 7979, 7980, 7981, 7982, 7983, 7984, 7985, 7986, 7987, 7988, 7989, 7990, 7991, 7992, 7993, 7994, 7995, 7996, 7997, 7999]
    representative:
      id: 7851
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.10533110630034281, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7040573483961061, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5840168494766633, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.18633559791560228, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2225016629576904, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2988549550113595, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1430050170131922, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3477330287569812, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2725456384376663, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.0968912792803549, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.098733731091403, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9416425250120929, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.127315743594051, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.6907285497010145, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6560439506473799, enabled: true}
  - id: 155
    best_fitness: 0
    last_improved: 78
    created: 78
    members: [7923, 7929, 7944, 7976, 7998]
    representative:
      id: 7838
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4675418415486038, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3115262541082888, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.6945694092796577, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.652215150773041, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8533439975028512, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.18115740315986706, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.551093733104354, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2450845257241154, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.42659288964174963, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6929762787780753, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 156
    best_fitness: 0
    last_improved: 79
    created: 79
    members: [7911, 7922, 7924, 7928, 7941, 7950, 7955, 7963, 7964, 7966, 7970, 7971]
    representative:
      id: 7911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8200448566516356, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1730133710538201, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.31045263721889715, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5120935387611043, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8318372045439271, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.61896367283335, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7264239168242308, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.520812568358132, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.583393452430856, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1413925228171022, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5033822168707616, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
champion:
  fitness: 1.0124278957322732
  generation: 73
  genome:
    id: 7366
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
history:
  - [0, 0, 0, 0, 0, 0, 3, 6, 20, 0]
  - [1, 0, 0, 0, 0, 100, 6, 6, 20, 0]
  - [2, 0, 0, 0, 0, 200, 7, 6, 20, 0]
  - [3, 1.4457301018579312e-43, 1.445730101857931e-45, 1.438483288795518e-44, 0, 333, 7, 6, 20, 0]
  - [4, 1.4457301018579312e-43, 1.445730101857931e-45, 1.4384832887955185e-44, 0, 415, 8, 6, 20, 0]
  - [5, 1.4457301018579312e-43, 1.445730101857931e-45, 1.438483288795519e-44, 0, 500, 9, 6, 20, 0]
  - [6, 0.4653638036933314, 0.004653638036933314, 0.0463031138359016, 0, 696, 10, 6, 20, 0]
  - [7, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 700, 2, 6, 20, 0]
  - [8, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 800, 4, 6, 20.01, 0.01]
  - [9, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 900, 4, 6, 20, 0.07]
  - [10, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1000, 2, 6, 19.91, 0.02]
  - [11, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1100, 3, 6, 19.67, 0]
  - [12, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1200, 5, 6, 19.71, 0]
  - [13, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1300, 12, 6, 19.64, 0]
  - [14, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1400, 7, 6, 19.53, 0]
  - [15, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1500, 1, 6, 19.46, 0]
  - [16, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1600, 4, 6, 19.49, 0]
  - [17, 0.4653638036933314, 0.009307276073866628, 0.06515093251706632, 0, 1700, 4, 6, 19.52, 0]
  - [18, 0.4653638036933314, 0.009307276073866628, 0.06515093251706638, 0, 1800, 4, 6, 19.59, 0]
  - [19, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1900, 7, 6, 19.62, 0]
  - [20, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2000, 5, 6, 19.45, 0]
  - [21, 0.4653638036933314, 0.004653638036944218, 0.04630311383590056, 0, 2100, 8, 6, 19.38, 0]
  - [22, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2200, 8, 6, 19.45, 0]
  - [23, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2300, 5, 6, 19.43, 0]
  - [24, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2400, 5, 6, 19.47, 0]
  - [25, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2500, 4, 6, 19.53, 0]
  - [26, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2600, 6, 6, 19.57, 0]
  - [27, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2700, 7, 6, 19.42, 0]
  - [28, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2800, 7, 6, 19.36, 0]
  - [29, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2900, 6, 6, 19.34, 0]
  - [30, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3000, 8, 6, 19.33, 0]
  - [31, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3100, 8, 6, 19.29, 0]
  - [32, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3200, 5, 6, 19.25, 0.01]
  - [33, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3300, 4, 6, 19.3, 0]
  - [34, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3400, 1, 6, 19.37, 0.01]
  - [35, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3500, 3, 6, 19.36, 0]
  - [36, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3600, 8, 6, 19.24, 0]
  - [37, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3700, 6, 6, 19.39, 0]
  - [38, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3800, 7, 6, 19.35, 0]
  - [39, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3900, 7, 6, 19.29, 0]
  - [40, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4000, 6, 6, 19.3, 0]
  - [41, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4100, 9, 6, 19.35, 0]
  - [42, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4200, 5, 6, 19.4, 0]
  - [43, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4300, 6, 6, 19.48, 0]
  - [44, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4400, 8, 6, 19.37, 0]
  - [45, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4500, 4, 6, 19.57, 0]
  - [46, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4600, 4, 6, 19.56, 0]
  - [47, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4700, 9, 6, 19.76, 0.01]
  - [48, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4800, 4, 6, 19.63, 0]
  - [49, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4900, 3, 6, 19.69, 0]
  - [50, 0.4653638036933314, 0.0046536380369340356, 0.04630311383590141, 0, 5000, 2, 6, 19.61, 0.01]
  - [51, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5100, 7, 6, 19.61, 0]
  - [52, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5200, 5, 6, 19.99, 0]
  - [53, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5300, 6, 6, 20, 0]
  - [54, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5400, 7, 6, 20, 0]
  - [55, 0.4653638036933314, 0.004653639843993199, 0.04630311365428886, 0, 5500, 11, 6, 20, 0]
  - [56, 0.8976594302798769, 0.013630232339732085, 0.1001887019176719, 0, 5626, 6, 6, 20, 0]
  - [57, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5700, 12, 6, 20, 0]
  - [58, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5800, 3, 6, 20, 0]
  - [59, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5900, 4, 6, 20, 0]
  - [60, 0.8976594302798769, 0.008976600488045768, 0.0893159849712569, 0, 6000, 5, 6, 20, 0]
  - [61, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 6100, 1, 6, 20, 0]
  - [62, 0.8976594302798769, 0.008976594319992572, 0.0893159855911481, 0, 6200, 7, 6, 20, 0]
  - [63, 0.8976594302798769, 0.008977045328599227, 0.08931594036555476, 0, 6300, 7, 6, 20, 0]
  - [64, 0.8976594302798769, 0.01169118062358718, 0.0930491198917632, 0, 6400, 5, 6, 20, 0]
  - [65, 0.8976594302798769, 0.008977061110931477, 0.08931593879725175, 0, 6500, 5, 6, 20, 0]
  - [66, 0.8976594302798769, 0.008976594311269947, 0.08931598559202507, 0, 6600, 6, 6, 20, 0]
  - [67, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 6700, 10, 6, 20, 0]
  - [68, 0.8976594302798769, 0.008976594302798777, 0.08931598559287637, 0, 6800, 10, 6, 20, 0]
  - [69, 0.8976594302798769, 0.011337672681000738, 0.09212410551361519, 0, 6900, 10, 6, 20, 0]
  - [70, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7000, 10, 6, 20, 0]
  - [71, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7100, 7, 6, 20, 0]
  - [72, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7200, 5, 6, 20, 0]
  - [73, 1.0124278957322732, 0.0191008732601215, 0.13395216910887822, 0, 7366, 4, 6, 20, 0]
  - [74, 1.0124278957322732, 0.010124278957322732, 0.10073530372299076, 0, 7400, 6, 6, 20, 0]
  - [75, 1.0124278957322732, 0.016938280850230823, 0.12085635797115057, 0, 7500, 7, 6, 20, 0]
  - [76, 1.0124278957322732, 0.010124509667446017, 0.10073528056169138, 0, 7600, 1, 6, 20.01, 0.01]
  - [77, 1.0124278957322732, 0.010124340485531166, 0.1007352975410328, 0, 7700, 2, 6, 20, 0]
  - [78, 1.0124278957322732, 0.020308575833518326, 0.14173258920872914, 0, 7800, 2, 6, 20, 0]
# checksum fnv1a64 5253b5c5caf81487
