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

rng: 5165467788583851889 10190789466162596395 7728921119389279707 17953581369805912054 4678877451791579985 1562386265008799663 6579992326659066597 6047676248646691415 984598993585870266 5222210393358920991 15696630978314488493 17689074182487674483 10632542703841387604 6688316662182309612 5655228970886002150 7662458990766525295 2175945254315394116 1758799353340662663 10946994109040294815 6146297263130319704 10551349728510987465 4012965570990542227 3868745896730902579 6445615833194129000 8413991804340583156 17373608950112747543 15810661765054539880 5221856417182982679 3368339132457962732 4640620909469193941 7560621591173561851 9921074969879729659 17829039428307604261 10840752776526562048 12836996635183971755 4265751843368149122 2080924201021733042 15326379125557327257 4950362621440707572 11972283704010145310 9118271025311333838 9074760827501561646 7088949139124262656 9917081546734836722 2603634020136803592 7093414951164499084 4923625234968601114 2713899349570782404 2043681424265432841 3714741702616846453 10774668657411026847 10202868567516249610 11871353325408420781 8206462267352950809 13718354531580508953 3410143755333086367 13695657549345079328 17031115242108006159 16569358791432876030 17395685829785974172 16022625680451364972 9217037938286783828 1156920311446485899 511643298740795777 12827315137821685720 11912172494845234266 3035834768327263637 6743524686122966675 13663404057081186525 7584629260728112757 1492112009873184722 16560402383321181672 1404432415842683240 11578566468778455789 15763112235779669303 3403087127004210421 1792926465530974058 2047941592770726862 4433334963034230349 3987421566194856819 9290870455320429669 3679545212149459722 8948670137180716647 14872103772911262897 18208463453547024109 7294838617385458461 5877469840807805963 1248899479212640561 3108351971610458740 1770617765337739725 11395192188502490826 18359914905984491090 3821554168169316039 11702480421469054711 14559720473992590569 5346486705210064077 15647666722020711292 14719420268625600751 4679243163177268088 16104380095047836442 638990775259887428 10897757321654835307 15158186059543149794 2726203095088699253 15725678279767374960 7868289775793060538 14972781077132902358 12069091448901134125 1332617444897012036 6986526024180882107 15775476431716567861 17127106729549939560 6083646202069037662 3586682808422145285 3113047591814211576 9364032186297058530 5454542905583058346 10795741394194476619 1247736169603053262 7622853990323949514 18355993734968376377 2808182054421928804 5714414740914327243 15455100978986598410 5466749655149828957 3807001704214185334 920221678210659789 11983716440583963704 2399386078620060322 17304775599709465517 3710151009553192462 11882917231633259325 3784710913167928375 16302633462230588625 11227116701956201635 6851807209882204538 2780137344593455712 17087175058002410311 4429875312680100030 14679026674808427328 10800123141346796067 13754581268490316854 16376310360883951133 7362291214979597649 13168697568346113348 17911094548904655917 15890536484597431170 2038777549861161369 14206222795730139699 91189104184670006 7275306191152506551 15160906060787927070 11507965325136707312 12552837972356586828 16627234810488445013 1462581980228084628 5912030181197274199 11389532941131513001 8501222097168016896 16426906282788744548 12399448069570784720 3547858082681131301 15663790456797175633 6176566670980818484 5041458815910122101 4448928337676048320 7667654237380113287 3443023289096465144 9684433893414291777 13497143332018298791 15590238715282425042 14290592413607709031 9698561786949689653 18428563606542353849 7046155727532773354 18134014935842694426 15889751894261129592 6018175081934394539 12218251237085322304 16240766054111698889 8252611185258669473 15766804767508212069 3308503231812409056 1501173452023494822 12729032569905405073 16597467142916177488 10652550805637710362 12781494619598644124 12071541210627291330 2458461891512413139 10828117477646899054 15464232438783105292 10139219517339241350 11306676974057012557 5962408921653425488 15963239541121404992 17059633405507741273 9954789622698836943 16279198159820363908 5661518400817549669 2661681498849787751 9896165289178120790 592926283836964093 11518641056591504578 8428766935403075336 6384800872971516443 18318441560401136150 5654498880835061376 11089692054303601102 14410803915917344656 17424138361500257641 1961546567060735626 17599227816854967067 16327559561411745019 16521088111261346231 13373387429177506111 9267622781843914096 6444575959922140936 855231992715989712 8401070375152482031 2782891010106304102 14745149986447639059 16932551311928307548 6132650888462618219 15867468226492596176 7501832843256842791 18282205801060159695 17564385057663938451 3890653672855285087 12443771425238137241 17814816842632219182 1248265122819656758 6976816236207272148 11412235405295058628 17509525699681292289 12707974042679769866 7874891012946733280 11827968029028923406 7047696303473395490 16590714833853912017 7269393496924010943 3310027047614423573 11167235819127740547 13855080563175120215 4599225164226222528 13280013852472787863 2184192334790815219 3321598499562237629 11137915283661231391 7649278082051938330 15744428612035951666 2376344658009890215 1803649472052287012 15800963639210226253 13100934560320151478 4679171879996331906 13865185736505507460 17091123150043290441 14871456319599721482 10019940058292350933 12202447249533001837 3919284332987864693 9790884245201053693 10418199238857133842 11860715005860700853 16922985311215757813 3485521315478616796 7776354385205809970 12086290327562129083 4076288297398505137 3948690756885202936 6363864272766295881 4788495241023049538 17965684142702404653 1477410309888587672 15526014031447656821 425993157960575934 16208751799255294559 1134083735934404590 14022392038541341969 12291001201349842959 896967609845154782 15707882764280528878 9545383297679918653 11153510381694372724 18282689569317477166 5288546590558838301 15852650833448633598 11539251753529957324 17248476411620633464 9176655517398598619 1670162106523534138 17656284883151449494 14814647801001937649 14587252901785494928 13373597216227099991 6243618254625944845 7207777638656207729 11558602463267093417 6001665147826234362 12377580559984567190 544684588264764415 6496735988314560890 16887926455300393098 12274561711993962284 17276018874846692527 8341356329881310828 6706225019470250156 6288726146914538427 4163352112756759714 14001750767937369812 10429796059892306373 228
next_genome_id: 10100
next_species_id: 28
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 9, 14], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 7, 10], [4, 8, 12], [7, 5, 11], [8, 6, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19]]
  splits: [[0, 6, 10], [1, 5, 9], [3, 6, 11], [4, 5, 7], [4, 6, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7679886690406186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26222844350243935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0346907571745887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9535413247885178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46742312902948435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10052072901985487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.014943535077925063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2071022303209258, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08343300819657196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39418329296504895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141003809452454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2628817330419726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1132964893652133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.14372799577573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17837046835952908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.305343450525566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.711461450774163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22537191818666524, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4704620169634801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05155436420091791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.889988836721272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8808108798301932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7620853845068332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14754864901349918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3579056707449824, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20610347396538814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1616725117074023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7420972761278257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8930695170164471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2526463405928583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7679886690406186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1306966396930238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7848824097538292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8692012189440015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46742312902948435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10052072901985487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.014943535077925063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2795521774408223, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0411614309094255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20761943962232976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.708296598543021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1767201033507162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.794907899318821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3774454967129173, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2526463405928583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.649623505042531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7848824097538292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8692012189440015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0698092884118404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5503192479441018, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1914573885959251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2795521774408223, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6168682996722407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1413167976204743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.141003809452454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4406507349547242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5710723432138134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.14372799577573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17837046835952908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4395899209417151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23852684666772228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22537191818666524, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8111611216576984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22206430533560373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05988786328548769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4406507349547242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5587084640157736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.162081552581317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23327437908797652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17574352134195703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8930695170164471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5817170722385648, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43088381152301225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7679886690406186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866663049372778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.150830710291212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46742312902948435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9832281830617448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7349308006674866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20761943962232976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16316052100823553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7999339659704124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.557032799821871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1767201033507162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.939088225211353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5817170722385648, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8111611216576984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7964077730841177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.649623505042531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7848824097538292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.557032799821871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8798677396992978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0625686954401043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17574352134195703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1461281324196018, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0411614309094255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6439677362110559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7848824097538292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8692012189440015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0698092884118404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1914573885959251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3137416973352907, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0411614309094255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20761943962232976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.649623505042531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32990155598695936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5587084640157736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1767201033507162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.939088225211353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2440587745365945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5233015217353714, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9320021319959243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20761943962232976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.649623505042531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5941387733170662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3187169951455824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538290613505822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7641633073786019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8930695170164471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5233015217353714, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1346736795089873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06819530720478251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3076994524187112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.518793824853712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.037882551398115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0065089843510733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01154635884522176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7641633073786019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3603736719847572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.251846202769173, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6168682996722407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4114852293963147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.070290472134338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1132964893652133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.14372799577573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9237506840868424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.305343450525566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5210911459066245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22537191818666524, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20610347396538814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4094034353645237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7420972761278257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2531822327078506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01154635884522176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19369588293680734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8959017588341847, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5483285778810685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7073669204761381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.070290472134338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.015510584737186361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3201250496821308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7575403879592015, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3665791048278835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9200489033348623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.086179764461612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5587084640157736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.162081552581317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5503192479441018, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9997703075092979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2795521774408223, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8111611216576984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7964077730841177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26222844350243935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8705042740726636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9535413247885178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46742312902948435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23327437908797652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.014943535077925063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2071022303209258, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4366488812902578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4440172728029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3638297018346615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8692012189440015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0698092884118404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5503192479441018, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23285686991048177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.728412635302639, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9710281808655237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.649623505042531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.070290472134338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8692012189440015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.015510584737186361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1346736795089873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20610347396538814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3076994524187112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7420972761278257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6829947815378916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.014756183875737627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3558279711216907, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2283542951290762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0181416785109727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5542823065425817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37686871558658297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7907598039627535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8035804045030401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01154635884522176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2217445623190661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.895745627835742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268824282727838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4565133794770513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5542823065425817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37686871558658297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7907598039627535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8035804045030401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8945679824756905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2388663708171546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.895745627835742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8912444035256883, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2283542951290762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.82608463386097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4061627435769914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4820425499144196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7646173323702989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5924074233221706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3316442839527627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.624970876061684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.093650469371717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6819839035694207, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.53723472159355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8017038510092966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38334436073165024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4820425499144196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.178339202125615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6098163541201314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5286379062765882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.739968346240909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.093650469371717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4793684353090335, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1541525717765024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8017038510092966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1939587790418842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4820425499144196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.16227168050508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1580905571696594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.655867305420858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5380264464342697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18021939765400385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08187349452271608, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.220505754313729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8017038510092966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38334436073165024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4820425499144196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.234517113492248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1580905571696594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19525461598581306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.858791840020807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.093650469371717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8926459951111096, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2283542951290762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.82608463386097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5733331821841301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24562232051675048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2452954061394004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6457025863228105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01154635884522176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2135614047793504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.895745627835742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6484887734218294, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8213727256926604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.439074735238976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8303926725797788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4820425499144196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2452954061394004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1580905571696594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37797162295282877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9536122929465405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.337897338092559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0614117760608943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34588122075213446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9334587007405348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8900657032878438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.107901698384222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.338706123141014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.093650469371717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2291739374728134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2574310501555375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1939587790418842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09466647461701394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.234517113492248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1580905571696594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3316442839527627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9880207617805754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08187349452271608, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8213727256926604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6231485853299574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38334436073165024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8055328168512914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.234517113492248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1580905571696594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7824315685810097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.093650469371717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08187349452271608, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2283542951290762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0181416785109727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1939587790418842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37686871558658297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7907598039627535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8035804045030401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3316442839527627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.895745627835742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.135201672579652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0614117760608943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.441785685379486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34588122075213446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3287075364304486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6233754296383718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.107901698384222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.338706123141014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.895745627835742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32224581599655683, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8213727256926604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.547337815639873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4811492146178812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2617652457561026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.234517113492248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.460588044646974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34136849333535646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6631416741975162, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8926459951111096, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8213727256926604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.858042729305811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1939587790418842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7338661393953282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.234517113492248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1580905571696594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06912241901980098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2966332997133256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43557479527768533, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2283542951290762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0181416785109727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.04459515589674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5435904945119201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7907598039627535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8035804045030401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01154635884522176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2217445623190661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.895745627835742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1090636653428383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.514696592148407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5004699083712402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4820425499144196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3020563547814237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.460588044646974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39203704772088876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.093650469371717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2564373411361661, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.220505754313729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8017038510092966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38334436073165024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.107289017750359, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05967421517644422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.541546880165226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.655867305420858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0809400742901816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2283542951290762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2711393302185203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1939587790418842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09466647461701394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.195514694423763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3020779205047806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01154635884522176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.016410497078168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08187349452271608, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5624030700446169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7101752330379165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5004699083712402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6350727702270637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.930768415835505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2455804896309024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3316442839527627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4883000883503352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.093650469371717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8926459951111096, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8213727256926604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.514696592148407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.189148719843675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5167559796174686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2452954061394004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6457025863228105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.655867305420858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0075058287466088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9536122929465405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.220505754313729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8017038510092966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5542823065425817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4820425499144196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5015362147995224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1580905571696594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01154635884522176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2217445623190661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6688849014305065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6904050919581706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.514696592148407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38334436073165024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4820425499144196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.267374925139362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1580905571696594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44429572807247597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.093650469371717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25112499303005564, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8213727256926604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.514696592148407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1939587790418842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5167559796174686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.234517113492248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.525298024033033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6427110221334814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7297674992523007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3291317756528579, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.135201672579652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2574310501555375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34588122075213446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.234517113492248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.140838351440713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3316442839527627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.338706123141014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.895745627835742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35525255374343845, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2283542951290762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.095537868571138, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5733331821841301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37686871558658297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.195514694423763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8035804045030401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5235633704409248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.374846110412292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.895745627835742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39769764079167963, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3171561182195894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2888218099735762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5733331821841301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4820425499144196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.234517113492248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.141772318266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01154635884522176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2217445623190661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1986983041688477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39769764079167963, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2283542951290762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8017038510092966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05771598918479098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.129682964049397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7907598039627535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8035804045030401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5272111505068948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5948957271524302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.093650469371717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.566871125292731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0480317840120597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0886228156162594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5740780401322483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003295208624700119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9544282353287599, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9037945710936875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5635019792707201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.067489122546915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4416235701242248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5803371288673373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8501038212752414, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.566871125292731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.923236040097682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2104422891289994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5803371288673373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.27716791996188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.029257260473419, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5803371288673373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.605827609292803, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4681143249353013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7090448354127017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4416235701242248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5803371288673373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.566871125292731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.022705690135942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0480317840120597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6641956600098509, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5567078547621973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4249528357874308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9255854330881924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.86054332398002, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7090448354127017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4416235701242248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9322456690398884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5375594384323743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4416235701242248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5803371288673373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5068482205399851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8681380009456543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6537885607102305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6843343945679319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0480317840120597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5252210319841208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.344818164148016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23874850736480713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1413509429252206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6763475360555007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9657729733758407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4416235701242248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.525088839374554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43016259049520955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7090448354127017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7386190888526936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5803371288673373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9604142077207647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2222855613418224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0503380796617616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0211781691522965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5865267646129588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4416235701242248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2304675850002682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1651396441854236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.566871125292731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4212975929426044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0480317840120597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07063161623811087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.420272814191377, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5068482205399851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.138979333819649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8701744253987183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6654388539667797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7090448354127017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4416235701242248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.196780822186995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0480317840120597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7090448354127017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4416235701242248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5803371288673373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1463007603529234, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.566871125292731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207072869242395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.249899190943953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.313691674632624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.566871125292731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0480317840120597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1799504401038656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.801456789213552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0098475067355812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5164386106453888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.566871125292731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9704663481703157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0480317840120597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7818319817573454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5551859267802701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4262374371778054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0354271665363934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05776761515280948, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0986327481546319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.354020853152397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7594393975305103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9276929695541871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7265341920872601, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5820675883583687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5616359518764023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0978872270711704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0735642614886314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1183498745690255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.63575299049658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9026807851869288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.139072604493814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.846696385731374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.839554259347234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1400490418500286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6532138925556483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6420996796419998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0340632230663855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23180060101673494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9058308402362986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1818933990911886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8133202025603747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04148462894444499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2021186513180173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32375515089264634, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2862618187025285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.557523224182272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.510244002773633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32478672109319906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7259074232176514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.208454879821666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4766070500175348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8882492896181557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5176564238848047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8731000887428222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04126403525207034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5904057131259868, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.804812458521488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1950045741812625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7134048573677317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4618202445676818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6234990365656854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.506543889256239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9902708341992766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.009629569743973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7465971119512402, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5998128429970703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11888259599223083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8855528297820907, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7602231821704333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0891214143101506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3159950771066034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1244063771609738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2451290304364395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8957330199637387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6722360913130099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.818479228379886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5201425431839614, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0932958524302094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23508490733349952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.358959514298375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0435743583185753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.902842405906628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.044801220157258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09215564153678713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.292221253657404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.275741438826239, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7938896222639524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4628907530032724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6050398824397456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.77364178102646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7514725588046387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9925583892920993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41075806725872815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07662784186889571, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8577640159325917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0138133163530494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.057021438653896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.322186039186762, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4707911781668825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.004132028750987282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4351046810854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.668560230167799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9790099131217875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13986671223569036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8033621530015242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6241077282373848, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7326208848023013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.582880668663561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4419355096765685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.379494031063296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111974459139918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5276701914876804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.554455090090121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9900995332151538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45201924742328653, enabled: true}
species:
  - id: 0
    best_fitness: 22.669895820126168
    last_improved: 34
    created: 0
    members: [10000, 10001, 10003, 10004, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10026, 10029, 10031, 10034, 10037, 10038, 10043, 10045, 10046, 10047, 10050, 10052, 10053, 10055, 10056, 10059, 10062, 10063, 10065, 10066, 10069, 10070, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9926
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.2526463405928583, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6306086609461872, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.649623505042531, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7848824097538292, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.8692012189440015, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.0698092884118404, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5503192479441018, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1914573885959251, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2795521774408223, enabled: true}
  - id: 24
    best_fitness: 9.831577801810647
    last_improved: 97
    created: 94
    members: [10024, 10025, 10027, 10028, 10030, 10032, 10033, 10035, 10036, 10039, 10040, 10041, 10042, 10044, 10048, 10049, 10051]
    representative:
      id: 9963
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8213727256926604, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.2574310501555375, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1939587790418842, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.09466647461701394, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.234517113492248, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.1580905571696594, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3316442839527627, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.673594757090076, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.016410497078168, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.08187349452271608, enabled: true}
  - id: 26
    best_fitness: 4.640088011038923
    last_improved: 99
    created: 98
    members: [10002, 10005, 10013, 10054, 10057, 10058, 10060, 10061, 10064, 10067, 10068, 10071]
    representative:
      id: 9989
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6753990736971844, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.428752930725576, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9489734193183049, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.4592155712423893, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8621460028490358, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9993770115139332, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9338635152562693, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2680720800078797, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4799959104063747, enabled: true}
champion:
  fitness: 22.669895820126168
  generation: 34
  genome:
    id: 3415
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7679886690406186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26222844350243935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0346907571745887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9535413247885178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46742312902948435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10052072901985487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.014943535077925063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2071022303209258, enabled: true}
history:
  - [0, 4.031207231365423, 0.05267276434467016, 0.4091144956442537, 0, 41, 1, 6, 10, 0]
  - [1, 4.031207231365423, 0.11040879395082553, 0.4782407473162747, 0, 100, 1, 6, 10, 0]
  - [2, 6.894404758578618, 0.5323791484935338, 1.1610410111334928, 0, 277, 1, 6, 10, 0]
  - [3, 13.517748626906556, 1.2984547331336187, 2.1401865550228067, 0, 367, 1, 6, 10, 0]
  - [4, 13.517748626906556, 1.8061277460872445, 2.6764405147725947, 0, 400, 1, 6, 10, 0]
  - [5, 13.517748626906556, 1.605186834104593, 2.352595784775527, 0, 500, 1, 6, 10, 0]
  - [6, 13.517748626906556, 1.8235039242533417, 2.3622355667203196, 0, 600, 1, 6, 10, 0]
  - [7, 13.517748626906556, 2.0354605269987265, 2.546563964371896, 0, 700, 2, 6, 10, 0]
  - [8, 13.517748626906556, 1.623750185243534, 2.2381701228072064, 0, 800, 1, 6, 10, 0]
  - [9, 13.517748626906556, 1.6374633344677332, 2.4267985248488984, 0, 900, 1, 6, 10, 0]
  - [10, 13.517748626906556, 2.157418891141697, 2.69113390103492, 0, 1000, 1, 6, 10, 0]
  - [11, 13.517748626906556, 1.5687723634533561, 2.503014898012059, 0, 1100, 2, 6, 10, 0]
  - [12, 13.517748626906556, 2.1087607148956575, 2.42908013334091, 0, 1200, 1, 6, 10, 0]
  - [13, 13.517748626906556, 2.1130307320956074, 2.4229652313522716, 0, 1300, 2, 6, 10, 0]
  - [14, 13.517748626906556, 2.5223627956468118, 2.842624588594301, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 15.241652112573892, 2.428876823497612, 3.1218320920080873, 0, 1562, 1, 6, 10, 0]
  - [16, 15.241652112573892, 2.017272316861246, 2.611463622856319, 0, 1600, 1, 6, 10, 0]
  - [17, 15.241652112573892, 2.1460427814810394, 2.887960547622556, 0, 1700, 1, 6, 10, 0]
  - [18, 15.241652112573892, 2.477261361488717, 3.1567532273158525, 0, 1800, 2, 6, 10, 0]
  - [19, 15.241652112573892, 2.282293260995777, 3.154586255157478, 0, 1900, 2, 6, 10, 0]
  - [20, 15.241652112573892, 2.1499614774014777, 2.9057687742969773, 0, 2000, 3, 6, 10.01, 0.01]
  - [21, 15.241652112573892, 1.5592115099956263, 2.3936452168733933, 0, 2100, 1, 6, 9.99, 0.01]
  - [22, 15.241652112573892, 2.2886773014158748, 2.947591108106521, 0, 2200, 2, 6, 10, 0]
  - [23, 15.241652112573892, 2.289434889028158, 2.7169549207873036, 0, 2300, 2, 6, 10, 0]
  - [24, 15.241652112573892, 2.230275863080987, 2.634012621905256, 0, 2400, 3, 6, 10.01, 0.01]
  - [25, 15.241652112573892, 2.302649419669444, 2.828404764778138, 0, 2500, 2, 6, 10, 0]
  - [26, 15.241652112573892, 2.6885213562537795, 3.0580480570893505, 0, 2600, 2, 6, 10, 0]
  - [27, 15.241652112573892, 2.605570719502855, 3.3146449457776486, 0, 2700, 2, 6, 10, 0]
  - [28, 15.241652112573892, 2.236958840471372, 2.9525566370674783, 0, 2800, 3, 6, 10, 0]
  - [29, 15.241652112573892, 2.1928130202136695, 2.625239706757598, 0, 2900, 2, 6, 10, 0]
  - [30, 15.241652112573892, 2.238941883003379, 2.6442994298193083, 0, 3000, 2, 6, 10, 0]
  - [31, 15.241652112573892, 2.227319470216608, 2.7230582635894782, 0, 3100, 2, 6, 10, 0]
  - [32, 15.241652112573892, 1.9818941140826556, 2.4207811675022515, 0, 3200, 2, 6, 10, 0]
  - [33, 15.241652112573892, 2.0335692109634977, 2.605688010179283, 0, 3300, 2, 6, 10, 0]
  - [34, 22.669895820126168, 3.2300890474198356, 5.008932981613407, 0, 3415, 2, 6, 10, 0]
  - [35, 22.669895820126168, 2.816903592197394, 4.51484623497105, 0, 3500, 1, 6, 10, 0]
  - [36, 22.669895820126168, 1.8908336831147017, 4.085757269198655, 0, 3600, 1, 6, 10, 0]
  - [37, 22.669895820126168, 2.4915772098005453, 4.233232571609135, 0, 3700, 1, 6, 10, 0]
  - [38, 22.669895820126168, 2.6265674960534215, 3.8323138648251023, 0, 3800, 1, 6, 10, 0]
  - [39, 22.669895820126168, 2.3060718682407146, 3.2955535839210133, 0, 3900, 1, 6, 10, 0]
  - [40, 22.669895820126168, 1.8062248739950062, 2.950217243726447, 0, 4000, 1, 6, 10, 0]
  - [41, 22.669895820126168, 1.8803839176244483, 3.034102721756904, 0, 4100, 1, 6, 10, 0]
  - [42, 22.669895820126168, 1.8062856854720244, 3.194732122534002, 0, 4200, 1, 6, 10, 0]
  - [43, 22.669895820126168, 2.294329756792325, 3.7311886957594553, 0, 4300, 1, 6, 10.01, 0.01]
  - [44, 22.669895820126168, 2.680352723126355, 3.778446748413991, 0, 4400, 1, 6, 10, 0]
  - [45, 22.669895820126168, 2.439717651651853, 4.052582052521395, 0, 4500, 1, 6, 10, 0]
  - [46, 22.669895820126168, 2.3744972510690716, 3.450507492260721, 0, 4600, 1, 6, 10, 0]
  - [47, 22.669895820126168, 2.2425019198500795, 3.9363441163390926, 0, 4700, 1, 6, 10, 0]
  - [48, 22.669895820126168, 2.5176606746736145, 3.538384839045326, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 22.669895820126168, 2.480405574492138, 3.6898677590095814, 0, 4900, 1, 6, 10, 0]
  - [50, 22.669895820126168, 2.9665629952346197, 3.7288227277238413, 0, 5000, 1, 6, 10, 0]
  - [51, 22.669895820126168, 2.5658793344863313, 3.437054102364603, 0, 5100, 1, 6, 10, 0]
  - [52, 22.669895820126168, 2.1314838091332358, 3.341265963329157, 0, 5200, 1, 6, 10, 0]
  - [53, 22.669895820126168, 1.7271001233119136, 3.0141437097167008, 0, 5300, 1, 6, 10, 0]
  - [54, 22.669895820126168, 2.399455379691412, 3.430379706574812, 0, 5400, 1, 6, 10, 0]
  - [55, 22.669895820126168, 2.7371023952309987, 3.612067500460833, 0, 5500, 2, 6, 10, 0]
  - [56, 22.669895820126168, 2.8571072490721967, 3.7181482836744273, 0, 5600, 1, 6, 10, 0]
  - [57, 22.669895820126168, 2.531509312254386, 3.1403813266859344, 0, 5700, 1, 6, 10, 0]
  - [58, 22.669895820126168, 2.2749905282547163, 3.43451944600351, 0, 5800, 2, 6, 10, 0]
  - [59, 22.669895820126168, 2.045383358220282, 3.2328836263598224, 0, 5900, 1, 6, 10, 0]
  - [60, 22.669895820126168, 2.4511061631273696, 3.5395760164706043, 0, 6000, 1, 6, 10, 0]
  - [61, 22.669895820126168, 2.881552928516972, 3.5793010473668354, 0, 6100, 1, 6, 10, 0]
  - [62, 22.669895820126168, 2.4139848921007925, 3.5498520178101924, 0, 6200, 1, 6, 10, 0]
  - [63, 22.669895820126168, 2.667055426652989, 3.5990434961540467, 0, 6300, 1, 6, 10, 0]
  - [64, 22.669895820126168, 2.220225103900393, 3.313097949554804, 0, 6400, 2, 6, 10, 0]
  - [65, 22.669895820126168, 2.355078971797481, 3.1466013149549448, 0, 6500, 1, 6, 10, 0]
  - [66, 22.669895820126168, 2.547158332727755, 3.671841324347644, 0, 6600, 1, 6, 10, 0]
  - [67, 22.669895820126168, 2.109952561889405, 3.852119952636718, 0, 6700, 1, 6, 10, 0]
  - [68, 22.669895820126168, 2.0646394942766713, 3.1963976290409426, 0, 6800, 1, 6, 10, 0]
  - [69, 22.669895820126168, 2.315441614784008, 3.8140233885876036, 0, 6900, 1, 6, 10, 0]
  - [70, 22.669895820126168, 2.61650207645911, 3.7997941716351655, 0, 7000, 1, 6, 10, 0]
  - [71, 22.669895820126168, 2.4179960913739804, 3.5688332710030037, 0, 7100, 1, 6, 10, 0]
  - [72, 22.669895820126168, 2.314393583295913, 3.266419095695588, 0, 7200, 1, 6, 10, 0]
  - [73, 22.669895820126168, 2.1779298434588488, 3.192629813769384, 0, 7300, 1, 6, 10, 0]
  - [74, 22.669895820126168, 2.019991175708294, 3.275782290843568, 0, 7400, 1, 6, 10, 0]
  - [75, 22.669895820126168, 2.415844305784998, 3.177306237331671, 0, 7500, 2, 6, 10, 0]
  - [76, 22.669895820126168, 2.5962041394386386, 3.329980696184147, 0, 7600, 2, 6, 10, 0]
  - [77, 22.669895820126168, 2.4361831161467435, 3.3532051033328085, 0, 7700, 3, 6, 10, 0]
  - [78, 22.669895820126168, 2.0772501497886653, 3.0456397286242116, 0, 7800, 3, 6, 10, 0]
  - [79, 22.669895820126168, 2.348036367907251, 3.0878816428885734, 0, 7900, 2, 6, 10, 0]
  - [80, 22.669895820126168, 1.7280467214062845, 3.064673550278788, 0, 8000, 3, 6, 10, 0]
  - [81, 22.669895820126168, 2.2024058346971356, 3.3596552728818634, 0, 8100, 2, 6, 10, 0]
  - [82, 22.669895820126168, 3.28439904815699, 3.598401296259805, 0, 8200, 4, 6, 10, 0]
  - [83, 22.669895820126168, 2.4707640201652024, 3.445742071336052, 0, 8300, 2, 6, 10, 0]
  - [84, 22.669895820126168, 2.407668837429292, 3.4041960114807863, 0, 8400, 3, 6, 10, 0]
  - [85, 22.669895820126168, 2.416362005755569, 3.242285438446184, 0, 8500, 3, 6, 10, 0]
  - [86, 22.669895820126168, 1.9973320746413208, 3.076815119591719, 0, 8600, 2, 6, 10, 0]
  - [87, 22.669895820126168, 2.4569546385289134, 3.4813818208535374, 0, 8700, 2, 6, 10, 0]
  - [88, 22.669895820126168, 2.883044988665572, 3.854272723994168, 0, 8800, 4, 6, 10, 0]
  - [89, 22.669895820126168, 2.7133863109629863, 3.713860216123972, 0, 8900, 2, 6, 10, 0]
  - [90, 22.669895820126168, 2.717376125567438, 3.6026729344571784, 0, 9000, 3, 6, 10, 0]
  - [91, 22.669895820126168, 1.8096375026272034, 2.9840595556214615, 0, 9100, 3, 6, 10.01, 0.01]
  - [92, 22.669895820126168, 3.2779119119309383, 3.943978600389839, 0, 9200, 3, 6, 9.99, 0.01]
  - [93, 22.669895820126168, 3.0347957470785696, 3.7567444140364503, 0, 9300, 1, 6, 10, 0]
  - [94, 22.669895820126168, 2.8407421356368263, 3.6224983830837734, 0, 9400, 2, 6, 10, 0]
  - [95, 22.669895820126168, 2.9062824755043652, 3.937778035173776, 0, 9500, 2, 6, 10, 0]
  - [96, 22.669895820126168, 2.1164557813680265, 3.491038687460615, 0, 9600, 3, 6, 10, 0]
  - [97, 22.669895820126168, 2.3024530400985443, 3.058742953849677, 0, 9700, 2, 6, 10, 0]
  - [98, 22.669895820126168, 2.177288367404231, 3.3310548231244157, 0, 9800, 3, 6, 10, 0]
  - [99, 22.669895820126168, 1.8612070478973122, 2.806639902167264, 0, 9900, 4, 6, 10, 0]
# checksum 73da9f4b679bc43a
