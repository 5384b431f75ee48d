taugait_checkpoint: 1
generation: 10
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

rng: 2013334897050526564 9291504064961861920 17077757634585965076 4652833608996941277 5130713295635208261 17087361315170926674 6275223839202009915 17379515700975036877 16536308476700718548 7011184694039054300 3765760752413161502 2122969519214617064 12861243526408826902 3434509813964267487 8939787274668313337 18263930003517501458 2825817141887213447 992521774352387200 5214674061020066744 17056743416591912387 12540446777316085135 286131759034402331 6050818892123868128 3986046104826476201 16787598775019897168 16139459907917597088 2729672783216047711 6827156048386711641 888780270674225358 5335905582060446022 13255194234951695447 14803869449940460470 7274673284261735348 4925866663869066916 6122448587197172287 7283467108970300401 5563518153339095842 8812723517799349744 11387481897807979600 18105699725394825677 15445778606946627887 8073614645908139685 7406537354895785630 8918952430420273592 16200614188595165939 6369311332445478979 16300544272268408906 3634417721584030326 6895022082410676188 13231552200174644985 11745194973166077280 18274325922612291607 1067207800335960435 10432342991134197057 7660550925170874175 11577272607295657061 4158214108479926458 15136586519728099605 7817383131638009555 14667498665839265926 4718177381853733391 15541017834334376230 15098853910094283949 5043690016207162380 7239969582473802205 3655215751179185412 9881459869654489795 8966054233409684898 4021745487768803625 9959053813959657465 12592591011681006266 12863847174989314806 8190527481294725797 16800306002358312042 2829600114384062963 2246761424580112181 2008094402689993436 5242404299702620061 14363671621868231552 10407926322723038060 9991425263779430418 14968792411167935207 14894190042439050535 12291948269051741180 3902152641149557984 18414417851982914175 7090980170963249402 15832583991237711433 12502300349026261321 3479292155010098942 17410612604113067606 17760074205932749939 5126295288060655579 3250989036501412125 12044670829826238512 9788883966692719554 7245711175409000967 8423888774528967882 7651888794642923641 15557616505156722208 13722240627309441789 16005895829165815975 2989128287093300123 14952917602357512662 4796754095964027311 9909978699898530636 148403590323958686 10231682678421788899 7298756164755597725 17563615045597517771 13289042685533916880 1036587568534501300 6098532944045328747 8307705016373867344 12985932764733801782 5029178431402232556 11812460021176266934 1215273211985224473 12295890677013273567 255212446878672354 13118881776475841037 580390643195694319 15881115869096674851 3635349075782714612 2642514972562340906 16645851734183450335 15038508059508840707 3704612776827603857 5980610739316520343 641151958055570070 10966502105670364795 16020688941618298266 2000667317365395020 7679873248338491805 14294219498352429670 9209027483790352005 17922989678634926171 5486309142909911816 1281714510824772464 6926757394462901643 11153319956187047496 13023210202113452375 758058834994231343 15226391803512158374 7846313133116645032 18244072104491101377 16932838706005181318 1964998785221158878 10382187621720981017 18145643685673247947 1726047540335284688 11118459042745932246 5579311246644037930 13072280073374813544 8183584334656877112 15340467983257682653 10687782292031740071 16209686078805545390 374112380349683045 9907398136301709038 13860345892707356587 10625858425194015291 8246843011082146368 13365433609097681314 18099355906387694349 5991979060044953506 2635684950125776433 9640418318836275868 12947265029958066048 2337942814700351250 16871002593413005953 16264835176712686913 5840653738362139533 8010807892034499211 1167486003452982057 15635299050818145843 16474812209839507824 1436908267165542881 2252510127246867054 3778703150333334638 8181221706699111701 2138462710577618979 930130636219732860 14164438657463059344 18266579963767436290 18242910145870485609 2635571917191667344 1427408796749930955 3511352610842053438 3576457753097603270 13803451526269086148 13286917670879636229 5537846006004645701 16724523866732089634 4921878164660222137 4701597150948821666 15613105558385255806 2733730000439309958 10562560849605641319 2215935441610781565 17087531886216232330 5779599862478015397 17656108251423580287 11857442596087252836 3808532876286021578 507863018852442051 16713502385807889783 2638009238684234565 3900861024141441544 361234007441733882 12281722693581057188 18211920713483136835 16139427337521089443 391160775171934295 8266117513810281156 4462958048407289184 733377718965774690 11401293590549008604 12235851171330982657 3554527737410394575 17442574547932371580 10270131549949506149 5053350575554001001 4374750623951525276 918937436072958621 17731995558664054818 936186341248419969 15576009247487669579 6348324860526075202 9147231211915686810 366064259887505701 352779087184378426 124493685687500507 1126498393638233999 10647133114549411005 15413891813135432026 11922596191590154581 16434215210118630830 12464512424370668468 10220353283519688015 1734875175084172577 6090086097580837047 1567848123984212492 3718023172665704075 6648943008601779678 14134309592027100419 11886491758337401761 8332635818172763031 8551676445491197305 18250952078707809217 15998509926330795232 5438088091144641213 1232856711487919939 9984079364744497093 12652386380620571022 9830574601328402273 13510621938108211372 13002365366647055218 14950836774272567944 2208534881576477613 12988310633189844427 13841391615379498318 16210744825700205719 322925928084478657 11128795744777881047 18228277311637161037 2010866128040728102 11042146655696707137 15926388694903871564 4309194129568221275 3556688812249348278 9896270984891561071 5503861323956504688 10186694930447489365 7344171314388258938 7694608932520949057 7096177646219775128 6320792113475096974 13874096238063879396 13455871668683239382 1796780792703011734 692280871763864443 12813471216800712502 10220601202147520788 7018565275675887113 18307453148039103816 7054191837654571037 13618118140319596619 11988974855578687286 16045987295456128310 2915322165475007265 6470636394892703870 4943606674476729036 2954430656720772833 12201692977545030800 1798009671958946001 17286262085100432848 2767377547428986739 15123556207474922997 8808437948397134322 15724043590647914213 94838031673141315 15875525321298678453 11777714524908532099 3122831207786203044 12470507263835454978 15598098742857208339 15577920905925823678 201680414358919780 14052286791926446711 1752271983169428896 12682957063410668399 241
next_genome_id: 1100
next_species_id: 10
threshold: 6
innovations:
  next_node: 10
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21]]
  splits: [[3, 6, 9]]
genomes:
  - id: 1000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4691490781126009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.284688312511594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40368983510256673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.891735365540506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7951378613134552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1141827996632925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.164571074077916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8345817387667257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9605431201800297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 1001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4509582362315385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3146684595571672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32923160625214476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08675737169640202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.535272721191868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.289810211362243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1839831678766197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0559705956542338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1672089576045683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7780111232364408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6355202925612813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08470218383775122, enabled: true}
  - id: 1002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28729758851305964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03783766065960692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0788273032083078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3497536373302712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1933974835417764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8590050154482121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059301612271029355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.175834532500712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.517654422291374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3170552683488774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3662611804989775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7667133241150736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0103624276652623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.71771239706205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1344961674156813, enabled: true}
  - id: 1003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3583564103542465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.516958866059606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4858172815038901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9689533043875596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3311987267669805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20747923162867976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3265822410340866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4867078327527125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48269630305189065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 1004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4308302256069507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3342489578544745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.298025192114012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.800827632629999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3951130149191904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18202246606849104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4757549679365327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4105635448491893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24826667775943323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1558796270218357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32302849639981257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16540164025089477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5491593000990247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27074727301458457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9995292279864587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3123825397803088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18930566504318602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.634676549957933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22950523480051918, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2563320345195501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39061281753713034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0454230195976177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.082989929227626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0681177599848482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2394871211688412, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0285228006672065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17672651366282965, enabled: true}
  - id: 1006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5319668667673326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.061236909105228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1974249175681611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3787193017802578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4590287074517175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27579878886675396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0163540156104274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.018086604924747562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487308927763951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3166523698382582, enabled: true}
  - id: 1007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45798981589377047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.243141169486785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7628172205027648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4888173361010195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8415943548727091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3135088487993545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6886231787004701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071789246685457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8421943309917844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7671230579188463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24826667775943323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22300138391260121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.097779990181331, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05964523842795255, enabled: true}
  - id: 1008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1341309911408437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41994631745532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.516958866059606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4858172815038901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9497571534867992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47327738200984326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6488255229217333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07804899453992886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4121971609236987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4017539874430132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 1009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45798981589377047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.516958866059606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4858172815038901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0456505723483955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9826464981721845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06667595676828866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26768231497055306, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3265822410340866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4867078327527125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3028096508691222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4105635448491893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24826667775943323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27636192837471474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5318737656909603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 1010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.800170614369971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3165896594133192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7644202783528986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.286611809119016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2774717185237635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3756723564252573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2586335506300017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8590050154482121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8475013718878636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.517654422291374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9103202282436289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.035892038950513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0103624276652623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38405068864269687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07281563126587356, enabled: true}
  - id: 1011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9378524615347172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8111584069562896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3146684595571672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5900106640356856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2816026751219012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.112119203311126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22698461272121095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0559705956542338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3710324256270727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3899159654686075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7780111232364408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6355202925612813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9070517055097331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14641538139846422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8082176733006029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7976727719136456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18930566504318602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8743092607664336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4786942427139048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3721929691534216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19563232416511953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.620532018781881, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1541814204309786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.007207649571749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6033729349132306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04287315666581118, enabled: true}
  - id: 1013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4997920879502367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5130905207937253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715444437700344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4254846285010123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1018512730460188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1832260211338188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4209490469663373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8901696743864822, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7029123420168928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 1014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7521889849213756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7644202783528986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4729858414523556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.03539627598212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5045017012025272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.517654422291374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.377899743102572, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8016386393117492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.363407000320446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6109260560672292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8216830477701673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6164515620604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13261971563472186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45813085890074345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5301115830663045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9103202282436289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9101661578549115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7448401774630184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3166523698382582, enabled: true}
  - id: 1016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5109402391681767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.516958866059606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3152382536045957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7523745933300245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9497571534867992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9826464981721845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6156946341443466, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.385129488811726, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3265822410340866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05619727731611768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1815605896114032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7021434492921662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8997078865860428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6223700049581193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 1017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2338402244111049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5600105600914129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41013612016714274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5158285559547209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071789246685457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3310254298051845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5783681741559312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4982101310065226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5478564659584988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3822502400305298, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3518646948916861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027483907361727455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4068795536949783, enabled: true}
  - id: 1018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04664777670694864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3146684595571672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7976727719136456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12056917351274993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0559705956542338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31886844120001656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8592678706053332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0285228006672065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1961656129707563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09649940521741156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4277489261480031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.414685956553471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5130905207937253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3367237254022295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21249554471056836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17340013795041595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4411673464016872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5144012579052498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8859934893997439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2542953213270933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4888173361010195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07923446660934769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22430941389636727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071789246685457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07804899453992886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3681499130964716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4982101310065226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7671230579188463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.451852314868618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49668091233306827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6780074150713977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.601044579998234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8144197910230038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08689793958253877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18495545652657402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0434388149516893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32780620316250414, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44156629721696206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19563232416511953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6899867008988688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9920518482355969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.007207649571749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7828297376040458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6444116868658893, enabled: true}
  - id: 1022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7644202783528986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1374995518259987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41013612016714274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1866282536501549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5045017012025272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0996391717661216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38405068864269687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8799687569628867, enabled: true}
  - id: 1023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13572800189600565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6644223409603704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.85293973735618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2008798749725138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005059047067539499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9383043802642868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071789246685457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18202246606849104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2812964712052507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9724362177509809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4773016510790449, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3518646948916861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14088673824485942, enabled: true}
  - id: 1024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22868426653535007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04664777670694864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7976727719136456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2600614413822861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8483352696887199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5234102459562031, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4786942427139048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2420857846838096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.434986294256119, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.403345084020421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.006667749246159316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.326959107694063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17672651366282965, enabled: true}
  - id: 1025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.008995855309020723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22072330045790678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7670243876875245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.03539627598212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2600614413822861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.658879744331688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4671161016908057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.891735365540506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3102650789451693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1141827996632925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.164571074077916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17207863685439687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9605431201800297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 1026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1075873907801295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0871182022650098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.737115434178591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18534801169077053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0927514360647193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3303440501626176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4494109318002475, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19126977352869257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0706093041005669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47087979380435374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4935842829573396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9444492390654832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6933966049600848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.363407000320446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12009821123253506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5962843847097832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17057262966898945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.018086604924747562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.009419794920536684, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1578056364428253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9972970129507297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.479451852180613, enabled: true}
  - id: 1028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23853011527487764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05410214588294245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.110989100868131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5800359046774747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7691112157476119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.624187176962355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2420857846838096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8712921279010201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9622704753019446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0681177599848482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0285228006672065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 1029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0502596545867866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6019759979192024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.516958866059606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4858172815038901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6253614475302955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9497571534867992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9826464981721845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071789246685457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4867078327527125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4982101310065226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7671230579188463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2023034938743653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9585264162152873, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7136901244526164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5318737656909603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 1030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43695252622875647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16201605089606358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3497536373302712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30462436539758936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.014612941827679526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.008152009627058254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2935949903136774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9599400175308236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059301612271029355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6573530372134482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3662611804989775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7667133241150736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6852453656293352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7828297376040458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1069834231071025, enabled: true}
  - id: 1031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5878539090640382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.243141169486785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5611766960646192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4888173361010195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8415943548727091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19754929160054285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9221416353011531, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071789246685457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5783681741559312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5128352256419095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0036706186871938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9335555902735571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3518646948916861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21225495236336905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3073005505417572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8680698068758275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06268229157107708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.85293973735618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.694120508110051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18202246606849104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08113654452853283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45221395992204133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3841696120660003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47400226978699633, enabled: true}
  - id: 1033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4997920879502367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7976727719136456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18930566504318602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.634676549957933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30411907913307085, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2420857846838096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.753746388885127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4209490469663373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7793012743205585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1541814204309786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4218480294691989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6933966049600848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17672651366282965, enabled: true}
  - id: 1034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9577029195462456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5491593000990247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.243141169486785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.737115434178591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3361088362381078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7230600636382638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2360530408995156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2563320345195501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5783681741559312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7393813727513556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6825040218346625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4935842829573396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.009186054799691, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44397117886402354, enabled: true}
  - id: 1035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5491593000990247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06847860494485913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6781829106194923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2555808916539124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.022935056894153094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2147286024692643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2563320345195501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6825040218346625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17194787410378332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2316099954479546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.009186054799691, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27892025977811485, enabled: true}
  - id: 1036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.676897151785674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3276593147483542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5547342911162119, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.004976455231889568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6387095337098656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 1037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3118058450829322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41994631745532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3660824611408773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6076492692505812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41013612016714274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6244607268586584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4155561543142259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18202246606849104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9973038482783575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.451852314868618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0256952178866454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4691490781126009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3066379052731244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03647840880779585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.284688312511594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19662298808892564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10373899138395891, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0564410878153248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7748984007775326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1141827996632925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5104338281542065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.164571074077916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1071540140125298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9605431201800297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 1039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45798981589377047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8752684345898354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7325944890810068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4136692286426304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0927514360647193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0665054585891254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2563320345195501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39061281753713034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6697026138427445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22300138391260121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.097779990181331, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1639221716908662, enabled: true}
  - id: 1040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.642421743496879, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6644223409603704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04664777670694864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.768830406525346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1183436801022757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18930566504318602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4786942427139048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.753724701960917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1385542088504206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0285228006672065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5130905207937253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715444437700344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3303440501626176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4254846285010123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.753746388885127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.416418884826525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9444492390654832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20737712917199214, enabled: true}
  - id: 1042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41994631745532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6378151096076032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41013612016714274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4155561543142259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12186405185195615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07804899453992886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42694397264705075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3343729462187923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.199195482742759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2590437719401248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.008995855309020723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1658785564275485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4186675555592272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9080685336545906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4921901415765348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19563232416511953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9706305355591218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3801060962309872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7598729266015454, enabled: true}
  - id: 1044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6283299714821831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6416232224814802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4943012126210746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47619823332157885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9599400175308236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3703335455960173, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0942619595789966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11050855215929412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7667133241150736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7780111232364408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7828297376040458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1657246494016403, enabled: true}
  - id: 1045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9070517055097331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.363407000320446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026431597572185384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8247570835814231, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27579878886675396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4524463918410577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.018086604924747562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.042424801367282106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4973412278064824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6933966049600848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17768724780858292, enabled: true}
  - id: 1046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39279592716577993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7593517117396528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.516958866059606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8415943548727091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071789246685457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6765639972463222, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3857208300632895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07362191407206098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7021434492921662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 1047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.008995855309020723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4699176400735009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4997920879502367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5130905207937253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.037136755510285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3303440501626176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6218072710427308, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.753746388885127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4209490469663373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04096080734456886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3188163872955559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9444492390654832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6933966049600848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39964485728878324, enabled: true}
  - id: 1048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8343187376649623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0788273032083078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3497536373302712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4486320943886364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3261624076195354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.289810211362243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8085649624509708, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3412059194273787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3277729248098289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7667133241150736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6852453656293352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43068024762386004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2209617025400847, enabled: true}
  - id: 1049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.529892795526693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.363407000320446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26060623419310486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.516958866059606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4858172815038901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2924821623640647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4043252638036596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20747923162867976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9714135424143997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3265822410340866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7021434492921662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1822956183989709, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27636192837471474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1883187286458443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9458447085824733, enabled: true}
  - id: 1050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.363407000320446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5741326446750401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2464193403634644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27579878886675396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.119962710460405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2887921443198193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3578866475319334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29826727349844995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26331841865079614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5857616171826817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.055193482889030476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3221186484493289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.634676549957933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7735356288401863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2420857846838096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.753746388885127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4218103619741183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05166201878319263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8958033227885316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17672651366282965, enabled: true}
  - id: 1052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33308995132042896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.284688312511594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6598513055318681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9964096315404044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.891735365540506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7951378613134552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1141827996632925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25637665937449305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.164571074077916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8345817387667257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9605431201800297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 1053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18117079845549847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4490817536461425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4729858414523556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.03539627598212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42679760365284936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30819312728983267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7860449238390086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03479877428277911, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04763844805177464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.422819359326829, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2824468807084073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4858172815038901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7272775035309009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9954516478523423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.403217337355036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15262892359545271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8556068419930882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07362191407206098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3166523698382582, enabled: true}
  - id: 1055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4148385896239206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44175826495354154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3945892949231128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22786746497611182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3968303390688092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24862192195247013, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3743688826741193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02719711815710349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07085846615008512, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05726813824919591, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0868277980253769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6439071329645485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7402616526035545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2924624211858924, enabled: true}
  - id: 1056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9070517055097331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09368832273565425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7071249303410285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06563228404095917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3978420653030001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6017853028641644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4848745397382602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19563232416511953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4105635448491893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121334422887821, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5956651220781995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.007207649571749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7835619490682677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07674032745364029, enabled: true}
  - id: 1057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17857643125237255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.363407000320446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4614804241067636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27579878886675396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.627195836591582, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.018086604924747562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487308927763951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3166523698382582, enabled: true}
  - id: 1058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41994631745532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41013612016714274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8696605059368439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4155561543142259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1995101698283284, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07804899453992886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03392882238175517, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.451852314868618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19636956246619336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6154771499078059, enabled: true}
  - id: 1059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8454628556674082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41013612016714274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3054313597636733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5211370188122997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07804899453992886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0789535199733842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22406132388953592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.917970755165042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6401801320362595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12209828138068513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.097779990181331, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7912448373226317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18930566504318602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.634676549957933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6388853098778081, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16633835922629867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.01723367762781991, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.451852314868618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7146021928154107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2149471460962702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17672651366282965, enabled: true}
  - id: 1061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.429943267791689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1663957341606015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5900106640356856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0559705956542338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4822574377414068, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5783681741559312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7671230579188463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3518646948916861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12995121975674662, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26467750783417465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7261210819066481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09043090170725468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14765814574796443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059301612271029355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.218720294198338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6757265707076803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3662611804989775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6852453656293352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1344961674156813, enabled: true}
  - id: 1063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.764093676152616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4374633401727761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6192711467897233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6019759979192024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8498618979336798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8415943548727091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47882039085250416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071789246685457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.023486795995641532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5783681741559312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023707823137963935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7671230579188463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1377494546357702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9953595305759988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2157668620741552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0071207263246555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3995382018640177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2252819155586914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.308842105776824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0222981042165169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0849791021549933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.883944075930902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19094564882161252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5045519778487758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17097907440178645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12848904961984775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7172592783830536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2554189880563533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.847599645462678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4320317372853402, enabled: true}
  - id: 1065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5703487682223771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6728048785652212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2473368606484262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1881709437914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5900106640356856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3144142409134922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3122226837207727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8759170355446526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10099484917718828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8148274534279187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4691490781126009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.284688312511594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.38352345487495326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3249049943156811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7951378613134552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0076014091879912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.006822218094285737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6599308572136332, enabled: true}
  - id: 1067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4580811930264511, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41994631745532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41013612016714274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4155561543142259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.023503167842702344, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7942921184661945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.451852314868618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47360204484192847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6644223409603704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5349980807694292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4888173361010195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8415943548727091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6018549162185697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10451345349501828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3303440501626176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8942917171143898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16373706611914074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6965527236513378, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7671230579188463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13379203735013495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10739814315171975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9444492390654832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6043449412745586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1470168701500043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.008101893971678986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1467826785597959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.737115434178591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2400758571735458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0927514360647193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.673589105345083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9188092107610201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0928196294395891, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39061281753713034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0915440013063609, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7546476291730132, enabled: true}
  - id: 1070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.029276394596750244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8764243262281759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41013612016714274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2440210588764995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18222824183692377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05726813824919591, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4433203358441531, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2554189880563533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.136470076683386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5900106640356856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7704565368463188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.481129130073234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44156629721696206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7833827365219574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19563232416511953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.007207649571749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6355202925612813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17768724780858292, enabled: true}
  - id: 1072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1414825223564251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45386843255248865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3146684595571672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4495449232450819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0222981042165169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2440210588764995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.320814819874539, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4934460004412338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615764023104556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2554189880563533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.847599645462678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49147045639408277, enabled: true}
  - id: 1073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4392792563990457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4154607014990548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4530907445256204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2586335506300017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.621292219369275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5045017012025272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3265822410340866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08470685975558234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9103202282436289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5947611143688643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5318737656909603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9070517055097331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5066946823937871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14169315476710953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9935590750967769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40368983510256673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7704565368463188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6980986277899157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33138168911028115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.891735365540506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19563232416511953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8833655586456877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1541814204309786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8345817387667257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.007207649571749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 1075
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9070517055097331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5011085171543395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.723746743719729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7215719073476801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.143955476998591, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5376467880532116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44156629721696206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4986305343137354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19563232416511953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1541814204309786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4594976611915129, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.007207649571749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6933966049600848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17768724780858292, enabled: true}
  - id: 1076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6259225416428882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7708101820542417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3241716710324759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5351792178020596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0222981042165169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4786942427139048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2440210588764995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6567009194244662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5045519778487758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0681177599848482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6040434703613108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0285228006672065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22784588477969597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1591211954300944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6949644890840947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2525697163373995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43828137671671696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18202246606849104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4105635448491893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24826667775943323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1035612877176724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.097779990181331, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28729758851305964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20463126185001623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7644202783528986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3497536373302712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.722165333466688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8590050154482121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7849988435923396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7751644305857989, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7270835424724071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5114410515479835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1200638636879456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7667133241150736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6852453656293352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24187123987559558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1344961674156813, enabled: true}
  - id: 1079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11839686648785913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4509582362315385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3146684595571672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.163875196646369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4549030582782367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28011138413379577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.289810211362243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0559705956542338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2050507476626523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7001654013282095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8642039057874525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6355202925612813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9577029195462456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1318109742122594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27074727301458457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.737115434178591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18930566504318602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8553705411881034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3319931871723123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2147286024692643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8137484809118603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.424263621719612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0285228006672065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9545753276173241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17672651366282965, enabled: true}
  - id: 1081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5898488337322714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0222981042165169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2440210588764995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4072115064426687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7842267045294209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05726813824919591, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3011155003713769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14633342055747708, enabled: true}
  - id: 1082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41312607369216003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.704763913406246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09651818691306291, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41013612016714274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4155561543142259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1053386331161214, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7270869897912348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9762321877901412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.451852314868618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 1083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.800170614369971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7644202783528986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.286611809119016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0220138973444848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2586335506300017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8590050154482121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08029094213281984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9553529933595837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30512887832878954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2194816705000378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38405068864269687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 1084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30836703008951516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4729858414523556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1195849807831375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3215836613731491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5045017012025272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.517654422291374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7620299657533343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9103202282436289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7059717460064973, enabled: true}
  - id: 1085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6809654032233929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5491593000990247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41994631745532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008577831615965148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4155561543142259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7334366209705205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2563320345195501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6825040218346625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.009186054799691, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6477490826481023, enabled: true}
  - id: 1086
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38342268898880294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5491593000990247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27074727301458457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6146519108980241, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008577831615965148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.054859649381226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8001429392885915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20747923162867976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05750049771283823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5363900729478792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7021434492921662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6792471230524701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9833458950560208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7104141289069587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.174177381191445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27892025977811485, enabled: true}
  - id: 1087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.800170614369971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7644202783528986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.286611809119016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19284962481562445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7911775686296192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8590050154482121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1375391811210436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5045017012025272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.517654422291374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7927245548310571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0510817444139229, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0103624276652623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7356637549156959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5722875472060348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4997920879502367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5130905207937253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715444437700344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3282593895604794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6992429580182113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5815930409562629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3303440501626176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4254846285010123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.753746388885127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4209490469663373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6620834658601255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2795134878173059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20074790654443342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6355360795236917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4341981823126385, enabled: true}
  - id: 1089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13572800189600565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.105258447084423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.85293973735618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4508556672060994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1647459140496548, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8932790178690668, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4512634002201681, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5144012579052498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3141467840451729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4763936467757945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.011740862434608257, enabled: true}
  - id: 1090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45798981589377047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6873941785969557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5375989039654476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19125095164958067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10161596722794664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3135088487993545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0743655075187615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8590050154482121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1499316552774757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.517654422291374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8815352442723126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4105635448491893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.363933003019064, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18789589948237867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23441465687238144, enabled: true}
  - id: 1091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26309504271931694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09493011726557227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4786942427139048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2420857846838096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.753746388885127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40336631361159636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08539627792505058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17672651366282965, enabled: true}
  - id: 1092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3033479231926863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.162505409410878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18930566504318602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1161099655394964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.634676549957933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.765357010593389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4786942427139048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2937383454156026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.739681649878705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2904478555491514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09982950770693075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0285228006672065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17672651366282965, enabled: true}
  - id: 1093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9070517055097331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3146684595571672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09368832273565425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27881258308058565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9387942685572284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0885695459988054, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44156629721696206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06546152829677933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7780111232364408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6933966049600848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.008995855309020723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3315108249267646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2600614413822861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04843809805255511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0789535199733842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4105635448491893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12387492130608596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.097779990181331, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09284389001820825, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7943850482851098, enabled: true}
  - id: 1095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.008995855309020723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12563406570094138, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5309351046910334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.03539627598212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2600614413822861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07963028885883339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04654811380157081, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.35739926889618867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.637530601253386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.451852314868618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7142567349714559, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2085002905302933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 1096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35964932224179935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8624767571040104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8590050154482121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8120265909984943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9348104100839335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.044205028536661896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6431075610910486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5010997708090277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2702758896128065, enabled: true}
  - id: 1097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4509582362315385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4975026807879217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5900106640356856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03904363272115116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.289810211362243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5316175435892051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6076746440712367, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1918318340673038, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33730732234245236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5492431891559765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6355202925612813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 1098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11198323565364174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05507138458141407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.97111833936538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2147286024692643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9452471610233614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4805314250571915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5370618764313276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5822498328416118, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3188395559391477, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.009186054799691, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8730087462414411, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5665250552600227, enabled: true}
  - id: 1099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.800170614369971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5987933391099982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7644202783528986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7178962932259991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7886479539034886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26017414468228334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2272246562911695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3321946353264735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5524263463950134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7026625296568285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.517654422291374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9103202282436289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7655019500756344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0103624276652623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38405068864269687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 0
    created: 0
    members: [1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1017, 1018, 1019, 1020, 1021, 1022, 1023, 1024, 1025, 1026, 1027, 1028, 1029, 1030, 1031, 1032, 1033, 1034, 1035, 1036, 1037, 1038, 1039, 1040, 1041, 1042, 1043, 1044, 1045, 1046, 1047, 1048, 1049, 1050, 1051, 1052, 1053, 1054, 1055, 1056, 1057, 1058, 1059, 1060, 1061, 1062, 1063, 1064, 1065, 1066, 1067, 1068, 1069, 1070, 1071, 1072, 1073, 1074, 1075, 1076, 1077, 1078, 1079, 1080, 1081, 1082, 1083, 1084, 1085, 1086, 1087, 1088, 1089, 1090, 1091, 1092, 1093, 1094, 1095, 1096, 1097, 1098, 1099]
    representative:
      id: 917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.13572800189600565, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.85293973735618, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.18202246606849104, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5144012579052498, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 9
    best_fitness: 0
    last_improved: 10
    created: 10
    members: [1016]
    representative:
      id: 1016
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5109402391681767, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.516958866059606, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3152382536045957, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7523745933300245, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9497571534867992, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9826464981721845, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6156946341443466, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.385129488811726, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3265822410340866, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.05619727731611768, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.1815605896114032, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7021434492921662, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8997078865860428, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6223700049581193, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
champion:
  fitness: 10
  generation: 0
  genome:
    id: 77
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
history:
  - [0, 10, 0.10050888116446305, 0.9949479510276236, 0, 77, 4, 6, 20, 0]
  - [1, 10, 0.10902635145537161, 0.9952324572320524, 0, 100, 2, 6, 20, 0]
  - [2, 9.94385301612827, 0.2906170678753554, 1.2682491167380676, 0, 281, 2, 6, 20, 0]
  - [3, 9.94385301612827, 0.2946690473121559, 1.3522016463114743, 0, 346, 1, 6, 20, 0]
  - [4, 9.94385301612827, 0.19425697167652925, 1.1085535722573525, 0, 400, 1, 6, 20, 0]
  - [5, 9.94385301612827, 0.3161702689620448, 1.45754817193655, 0, 500, 1, 6, 20, 0]
  - [6, 9.94385301612827, 0.2380841497195727, 1.1593320128911149, 0, 600, 3, 6, 20.01, 0.01]
  - [7, 9.94385301612827, 0.3075864996594696, 1.2633781061964546, 0, 700, 4, 6, 20, 0]
  - [8, 9.9836888243723, 0.3379791194012147, 1.603073937632761, 0, 898, 2, 6, 20, 0]
  - [9, 10, 0.3124743791093185, 1.4718447288770724, 0, 968, 4, 6, 20, 0]
# checksum fnv1a64 d3500554608256cc
