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

rng: 17321344621585992064 3747525419746728962 1996956214884275493 3684774358181677168 4956678730328125419 6030024643823106181 16778185706746820154 13165016204572880555 9875469534820574478 2295072495111720125 6572698889660376603 992061169314662915 15243768405457465604 17197803716332574819 17381515011950884499 14831318602290706369 15771063851296478541 15043819379596414690 6198257442064213226 3624059817679776401 18156893821302896830 6039087598985743016 13268635412230298449 10459140903906232236 1000657398241501454 2780254817893963595 3884537263448425923 2430373912555498059 13606234740865113791 460119781407369655 7086203068875558515 15021219543598646920 5448293936389114271 18111094708636846490 1521152396445855045 3236566747597166171 16198284238202295956 8408290827570893224 18123986482789289444 7719738480523485937 14087883789710144494 11961150173137374624 16705146252426713993 13577655519128644712 16827321850830260032 13354775702118971267 13689707503168992646 12554659577361458827 5540743937142663343 15766309209351059202 17587290668379418054 12654895296066255794 1218351530162160902 1197551410083806976 4671484880080014814 18238359302797202540 7843010704924531581 3766903176679212421 7063193572006934122 10778193944994604316 13202092594177871568 14821363491661111709 12836362863732900772 11583920752580335900 47638494034992517 7391848869910096831 13000839983622268792 3105627508857119971 7109428503998501046 2158549081116399440 11846635117193812159 10115526229962868073 14463538302225384215 8403454851105785116 14417695606946043760 8289717905321349211 16918342458948195069 3259718728706258074 13022207122593900639 15488934862102592396 17946153639025023906 17074318156269658071 3258995110028098059 10557445745566761696 14954694737011226441 11151285414477840886 425889945762252822 5825568441318465439 18254134578328387131 5350879414454702990 17000021112790054135 15833139863467167114 6175970679907668331 99676764905466808 11654674151936287870 4488645411118900716 16897814831124263519 4029679641739527321 7433527083430206371 11150972487270774320 3341575121871054273 12363113367108297250 16465359064574324427 3566641312859916875 1308804522803772450 603070142314772097 12193872341395810455 14341302187682670798 5116543099022283074 4039588346113459518 3452395736840806240 7723663158758032165 11293538347791842361 16839912080411497707 16142521394758646354 1901666651530114672 9331022657623085996 4853812250655882242 8744087491699556185 15421363562770977002 11658291368483672011 10825621135975110871 11439063369924853946 17158237443075526880 1256316839979313575 4264966636700482485 7525680589310177099 16102699446050940744 13694633554328009466 17236818843752363845 5847530469788587875 5434954675471078338 16242859100608773091 48428885767526297 12792584254580007161 3925841693027962179 4954911448032512554 15068463321788720245 6892548518352346456 9059908966284187033 10158496870627399272 7448601316241035301 15405460365960107760 9996830019594704425 4611027101809162366 8701241446480826646 5804675962607546782 9272938637096113919 17862454254066500070 6352712942354039348 3997028087410354180 12171575869496028211 12659224426586144306 17075670946825680093 8351998278038983748 17636773616908540383 13918860403840108286 7547255883337170542 3243795473562128620 12787083409505735376 3726164062067103654 12661895137799003859 1408373650197848424 17988794666832277191 9040872132799198818 18120215184405951728 1472137500946527556 5163875448835621133 5339494982201104346 14342770333089693959 3907830441957856398 12312768246156680076 13998572420661370312 14541091953955908526 3151869969185032124 12598767562805486111 1691707436517836095 2774166012978079017 1608111013260220721 1150191183469457837 12055931605348817581 972547153679646395 338192002098737858 17044114880195938173 16347242532079677876 2671991167072152377 9821922777808906891 12413427853170095759 12426774639709876675 2634906609026625011 4832692701089871783 11155144756933893718 4386583934094411617 4955006649982759299 3443833212797925973 10995326856636060712 7458065580364012148 11547031659407801447 815033047937482151 8357231836327522078 16013365457391384992 15103953838811252309 5252505170331270870 16597636258217382074 11464506252713654176 6990178077729650237 4476053559103798263 14849127719702715522 15252378796823465759 16013822096266921741 7652117326217144860 2773648199903715038 8123094517517202888 4262519808067526309 13048027959757498161 14061614269449387901 1616840558474767657 8057140278105918518 2691338750670224787 4052985451308658604 17961936828484218095 7092160410747336331 3040827106718671383 2183021505329542732 15162181205955074527 16747840447477000391 14625796698092777499 3701907644334890533 15490468337914090679 5479833436976971150 5852419915433549434 5732875629378442919 8127772291861230135 8381655570209378524 7712153954922665440 5524700613578531360 5327697262275950588 3366535369114266757 11024336871134277303 6292608276042135415 17202581337205604913 621108486676127220 18080419126985422678 18080180282765975762 6327168505724116620 8618186297948297029 4446878027534722040 13391613832188441636 13885983149441666810 12638794843706167038 4453018735371806130 4672931767561072235 1823623564803897970 6424658050661643954 851027288252803938 12609689416528122734 7976627078600562227 1728772370667434959 7091890157739349367 16086839822007705504 4038436258670427359 10138030792296507444 10473168991513569367 8490421606973869227 960728728884893948 10339059064082071488 11302066489707255311 10677486676875279906 6625943643664749417 4357346061247788842 17902449429504428553 9886416785741083781 3918479677495340724 3727916169632442675 1990767827806566876 218273565553572644 13627695674782774180 1550564330234122482 9229269206094149097 2315716552904583140 12321356439555129706 5570739309438392683 5804551471359540740 15125259316617184646 1232551143918165425 13386177518090198041 820372117085503343 2853815846270092328 8581838571528704044 17486418283794269320 15742613088114898057 17887665839068285520 8040701649233644984 616910531582671372 13706281189515649962 11786722715292345126 8158656594199740619 2911801688822473376 7845726950378644975 2017060812818123318 1410913258616615991 15025291165609986119 15366156270121025565 8941433206181535457 5520622994622016075 13407114286073903798 14847976369303587297 11980538391156676832 12632262582485463431 13505300737620888344 10626317158266030271 18162855040487808287 205
next_genome_id: 10100
next_species_id: 41
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 12, 20], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 8, 12], [7, 6, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 6, 9], [1, 6, 10], [2, 6, 12], [3, 5, 11], [3, 6, 7], [4, 5, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8725689579382807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.407751061322505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1348237417455724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0036490016059834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12471981909076182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6806223573698711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1954201233603194, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30790058731937187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.284140231887646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8694450236374798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1348237417455724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0036490016059834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43445213646916836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23860414975714772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17016063815249954, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11694633966330781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.96953367047399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6987803255326734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.032328294317737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.541540136570424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014801814547059894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2544714837884545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6060349060011148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.234983958344194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19406943439346558, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8725689579382807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.68811498625173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7145612403503201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16659225031704672, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12471981909076182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07331975691174342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3056465805628159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.9024529799993792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19754605456599017, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1479751454865093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.96953367047399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5872464290559302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.89332952287618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0036490016059834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1332634676390642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5268419164619569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.606880476558452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.853642864865997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4765478377203303, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6801419448192164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.11851897825271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5957098300166865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25732044473081944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34326519820847623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0525248879396734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6570120945773549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8478468364952835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.556700067277817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20890326972144146, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2381849129081737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.68811498625173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17345836029907896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9901281430945095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09278779840387485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3630407240703096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5824084013904157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5150063524699762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.853642864865997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25177531138045584, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32415345842612475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9347450180633956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8694450236374798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569336213972929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2183762771720859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9906079469046625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5660401117121199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.058926156619482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2109361997314418, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5857815174435818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.407751061322505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.6378449806528703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9217354341321436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18201825668993699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17016063815249954, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20950651446553648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.497818581887998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.364688478897006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9901281430945095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.389932713056689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.199758429220798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43105141628487187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7286463587612461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.716526566857979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1011051957804121, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6716351948132184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.998361436819988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0028601606045283168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09681950516680443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4195329361222804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1332634676390642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43105141628487187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3023938703216245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.797960213175149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7617357491443961, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4136207797407154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.08778746119508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1824469979022427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09681950516680443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.541540136570424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3630407240703096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665943114539315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3023938703216245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25177531138045584, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42001730926983505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9347450180633956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6229357007019853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9901281430945095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8453977301112908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.199758429220798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5660401117121199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7286463587612461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5644991655710621, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.284140231887646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2176886628611134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6654107050724456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2183762771720859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1503910985121159, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665943114539315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3023938703216245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19406943439346558, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.407751061322505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7409858619944627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.021819201968435342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0036490016059834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12471981909076182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13093673229409608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2109361997314418, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013769359402786716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.68811498625173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5528679480495073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5996616392235594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5451345048258547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8035728423365178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5824084013904157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3023938703216245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2880585811848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7037427679857898, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0633546664157445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9153312292959211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7409858619944627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6375203272709865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2183762771720859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8723723993469545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028726814274649515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7424281029574107, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6801419448192164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.11851897825271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5957098300166865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.89332952287618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1247153890704906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0525248879396734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5268419164619569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.606880476558452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.853642864865997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7617357491443961, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9639235585004446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.11851897825271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1824469979022427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25732044473081944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.541540136570424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0525248879396734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46356439736269495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.662680634837771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.7237683849147345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.953772130579712, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20950651446553648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.998361436819988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0028601606045283168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5949817875855642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6116235989231065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1332634676390642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7091836554402973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.944783142594976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.1793151939796465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1011051957804121, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.443870173562656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9326068921767872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6250963730704757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8453977301112908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5577421922053443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5660401117121199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3023938703216245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.853642864865997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5644991655710621, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04503586929385667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9623506153351453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5900888221666221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5996616392235594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2183762771720859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0343463757072482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7590601874200824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.721149698771702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5102645368219407, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2381849129081737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.68811498625173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17345836029907896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5949817875855642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6116235989231065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6064942176832888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5824084013904157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.155826504182754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36880915028982014, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9560078006278073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.284140231887646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7409858619944627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5996616392235594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2183762771720859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08747435308300888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665943114539315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0726581403763804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6046812482975823, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.284140231887646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5872464290559302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.021819201968435342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.45473996552482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1332634676390642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24206200749712276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.191680893150473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2109361997314418, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08002538458341857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.998361436819988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0028601606045283168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.89332952287618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8453977301112908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.199758429220798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5660401117121199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4097955332951851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.262676255219859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7718149486559491, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42001730926983505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.310271360774514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5528679480495073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9901281430945095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5410664060500818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8035728423365178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5824084013904157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7286463587612461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.853642864865997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5644991655710621, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42001730926983505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.68811498625173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1824469979022427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7145612403503201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16659225031704672, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7714095067982367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1315726844361252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4138264867132013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.1793151939796465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2109361997314418, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42001730926983505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.779201237835707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9785171702989148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5996616392235594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2760907563151981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8035728423365178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3016645111131966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3023938703216245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24222587222202363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46600018204621396, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43121950548045873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9347450180633956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8694450236374798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569336213972929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9217354341321436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5660401117121199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3810699410995382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17016063815249954, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30790058731937187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.284140231887646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8694450236374798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.89332952287618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5262823378458767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2731635481357183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1973385319732312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.058926156619482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2143055229020724, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3495252784213221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.11851897825271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.704959850720721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17493746316919773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1247153890704906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6570120945773549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.058926156619482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20890326972144146, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20950651446553648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.998361436819988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0028601606045283168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.89332952287618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5262823378458767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1332634676390642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35011158021262956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2482407176138302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.1793151939796465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1011051957804121, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2381849129081737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.68811498625173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6142627820313256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7145612403503201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6116235989231065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7714095067982367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5824084013904157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.038846178378276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45932314197890833, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9347450180633956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4954206103405039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.89332952287618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4567286673495974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15661005538188116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20506630392543912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9416671274389635, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30790058731937187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.284140231887646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8694450236374798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569336213972929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9217354341321436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.343356446940095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.058926156619482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17016063815249954, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.152759943375001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5872464290559302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.021819201968435342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8015989639209267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5616100001312532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2501923203429494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.606880476558452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7617357491443961, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9347450180633956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7409858619944627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569336213972929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2183762771720859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42200718091910905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17071165461632032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2109361997314418, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20950651446553648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.081767913836312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0028601606045283168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569336213972929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5262823378458767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43105141628487187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20506630392543912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.1793151939796465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2819921852176657, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4603519942966643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.299860339813822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17345836029907896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5949817875855642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6116235989231065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3630407240703096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5824084013904157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.111256621948665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25177531138045584, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1345872206790737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.284140231887646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7405641142183318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8151390008860513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9893048212790951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1332634676390642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33090579546061194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20506630392543912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1011051957804121, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.284140231887646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2633900569838903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.021819201968435342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.45473996552482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2501923203429494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2109361997314418, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9276807807147944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.96953367047399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5218439988308567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09681950516680443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.541540136570424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014801814547059894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34489889998742607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3023938703216245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.797960213175149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9231112954241212, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38413289102581516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9347450180633956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.486566584033801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2776721913902103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9656856536748712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9887229408903119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35110709605754914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6550163421053212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3984470767962077, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7941221636777932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.6546731259518666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5957098300166865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569336213972929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2183762771720859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5660401117121199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.662680634837771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.923540245950874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2109361997314418, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2381849129081737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.68811498625173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17345836029907896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5949817875855642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7856570264085532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12471981909076182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0762196014435692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.4708713109413445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25177531138045584, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.310271360774514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.364688478897006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9901281430945095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8453977301112908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5660401117121199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7286463587612461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2109361997314418, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.121458744537382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7409858619944627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.89332952287618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2183762771720859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1332634676390642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5268419164619569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.01965599736347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19406943439346558, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20950651446553648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.998361436819988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0028601606045283168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.89332952287618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7118745969014952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1332634676390642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43105141628487187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20506630392543912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.1793151939796465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.39340118414871, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5255305649255465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.5355202283978135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7409858619944627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7145612403503201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16659225031704672, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2501923203429494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6462693720052494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.008572726109229878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2109361997314418, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8725689579382807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.407751061322505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.016226930042568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1348237417455724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0036490016059834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12471981909076182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6806223573698711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1954201233603194, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42001730926983505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.96953367047399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5872464290559302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.89332952287618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8015989639209267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1332634676390642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5268419164619569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.606880476558452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.366507134753745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5077028165181094, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48348967985030156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.11851897825271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5957098300166865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6132907476635869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1247153890704906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3442538140122857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4529780932620776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4170821080918159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.562193931449953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20890326972144146, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24348162054672046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.310271360774514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.364688478897006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3325537418575424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8453977301112908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.199758429220798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5660401117121199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7286463587612461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.853642864865997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5644991655710621, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04503586929385667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1231153199880632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8750698902005192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6597221724272613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8540705248347165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8035728423365178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.052712351161307014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2098288089538735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.166608184314147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7037427679857898, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42001730926983505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.68811498625173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17345836029907896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5949817875855642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.647361005783825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.497458281207246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5824084013904157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9087927425862592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.1793151939796465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2109361997314418, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17948510250098793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.284140231887646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17345836029907896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5949817875855642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6116235989231065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3630407240703096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665943114539315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3023938703216245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.404428446766366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3672824330427901, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20347446010581252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.284140231887646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.655158241189559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09681950516680443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.541540136570424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09887572014972201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665943114539315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9197456172356151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.058926156619482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17016063815249954, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.002444733945288713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.998361436819988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0028601606045283168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.89332952287618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5262823378458767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48846162989149944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4859987605191005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7752082792825429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.103354664875463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6002678297003319, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.005774778498484068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.223926185407826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7409858619944627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16927903464192062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2183762771720859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08747435308300888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665943114539315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3023938703216245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5107887968353264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19406943439346558, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.220704583181789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.986387071949225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44307337166992844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.143023477764728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16199572361123177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.351232861002265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4504540301547165, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3552909674374696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6086401658751576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.352092520696181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5001424848616844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16834138415278632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.259728764444038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6477924765467646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5559221854390488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.352092520696181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.749648876715824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.917522874660403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16834138415278632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.259728764444038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0094101905979707, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5102378527692457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9984697923739769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3552909674374696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6888708042398354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.352092520696181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.630235721778716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.907657245062663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8475565710076955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.259728764444038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.040883499259246, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.170011766376645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1002278261286547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.604269386483724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.451160936689248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.025603021414759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.389599315878587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16834138415278632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5815742603309504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0138016832986179, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3552909674374696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6888708042398354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3805013764568221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.630235721778716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0844388734533674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8475565710076955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7129472725095924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6477924765467646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5559221854390488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.121441941447836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.54670523169575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7649038777300872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36971051833335156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.676393408803595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5901015615065504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9891792524376637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3326747498057861, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49884274731185885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.489829505065563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2943694394799246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3850022202383079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0234157631010876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.259728764444038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7791005117044503, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.632055700999031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.237483159203135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4778957056804648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1000700446616527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9891792524376637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4062754445172877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3774245720407334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.489829505065563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6370234764494889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5428390572822847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16834138415278632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5901015615065504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0138016832986179, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5360388526928628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8839328488928303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.352092520696181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.106352201797304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5001424848616844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1675923582450165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7614249351258362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3521014392141181, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4683022585750589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2946829816801504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16834138415278632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.259728764444038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5381853531691188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7553905439488393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.012407850504593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7564755388062923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.493680162948359, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2535799383795343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1201996036269808, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9891792524376637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4062754445172877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.604269386483724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.237483159203135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5664306293775743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5710995893097297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9830972635069544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5755845387350289, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5559221854390488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.394847990075831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6477924765467646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12021162105812999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.237483159203135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7649038777300872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36971051833335156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9280727358001709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10806701419732226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2254383296229547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.931145419209195, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5559221854390488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4510776354105674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.237483159203135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36971051833335156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2885977362765526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5901015615065504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.237483159203135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36971051833335156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516497862552548, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9891792524376637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5559221854390488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.604269386483724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.489829505065563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7649038777300872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39506411862451996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3850022202383079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.818634443772246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1240606483935562, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3552909674374696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.050114402369301064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.632055700999031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.630235721778716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3263276141177198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8475565710076955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.149804960879093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1201996036269808, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5360388526928628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1715568151755638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9704617857881499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7292065037918094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1201996036269808, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5559221854390488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.237483159203135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2943694394799246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36971051833335156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3850022202383079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16834138415278632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5901015615065504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0138016832986179, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6477924765467646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5559221854390488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.632055700999031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.588595970646441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2908552871736352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9704617857881499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1962712351743354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14658929585827374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.764966579366955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4280423794438182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4146711034579852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02315621670676493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5360388526928628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5559221854390488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.632055700999031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.783783751825769, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36971051833335156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9430918445950971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5296112131813842, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9618292140603185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.553629990507774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.352092520696181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.630235721778716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.907657245062663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3850022202383079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16834138415278632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.259728764444038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.052416785935588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2758110267950107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6040546182370912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5001424848616844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1640521212566246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16834138415278632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4920560852515186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6477924765467646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23668222589424137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.659002291598799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.237483159203135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36971051833335156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3295621174644734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5901015615065504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46156606363317365, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2630316308311111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2755332280367972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.352092520696181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.630235721778716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.907657245062663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8591798090598957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2317086116836744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.259728764444038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3552909674374696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6888708042398354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.352092520696181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.630235721778716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.907657245062663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8379511645323708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2204205782002782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.259728764444038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8809724774578861, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2958477143083855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6086401658751576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.352092520696181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16834138415278632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.259728764444038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.632055700999031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.615786001244111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1962712351743354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07501663911040923, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5360388526928628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.632055700999031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5289782323863403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9704617857881499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0091530678140568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15778069425650676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1962712351743354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1201996036269808, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9891792524376637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4062754445172877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.604269386483724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.489829505065563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8899303732808863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3850022202383079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16834138415278632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5815742603309504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0138016832986179, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5487821478185144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6477924765467646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5559221854390488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.237483159203135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7649038777300872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36971051833335156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.663564621603002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9891792524376637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4062754445172877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3955645999506674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.489829505065563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6579766022227881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3882722855350558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0138016832986179, enabled: true}
species:
  - id: 0
    best_fitness: 2.0820697018369665
    last_improved: 67
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059]
    representative:
      id: 9942
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6801419448192164, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.11851897825271, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.990566727078825, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.256167420899815, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.914390182878046, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.22870713381709207, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.43105141628487187, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5833072276224767, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.907556656426898, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.33669528911853974, enabled: true}
  - id: 40
    best_fitness: 1.6898265817498626
    last_improved: 93
    created: 93
    members: [10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9963
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9967261267851306, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.20636129102423767, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -4.734679321846975, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3401929505496089, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5984890284105266, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9503608240803336, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.093959925471991, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.7727735257415533, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5034832265487392, enabled: true}
champion:
  fitness: 2.0820697018369665
  generation: 61
  genome:
    id: 6175
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8725689579382807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.407751061322505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1348237417455724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0036490016059834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12471981909076182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6806223573698711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1954201233603194, enabled: true}
history:
  - [0, 0.4967334970346294, 0.01848762644472206, 0.09066260203700349, 0, 21, 1, 6, 10, 0]
  - [1, 0.520443626486501, 0.0478298279634193, 0.14371134013406217, 0, 122, 1, 6, 10, 0]
  - [2, 0.957591151349883, 0.13974926130468554, 0.23783630742575498, 0, 273, 1, 6, 10, 0]
  - [3, 0.9870350518168045, 0.30273252008223406, 0.2687031550167333, 0, 320, 1, 6, 10, 0]
  - [4, 1.6898265817498626, 0.3290869486403082, 0.3704575033996738, 0, 405, 2, 6, 10, 0]
  - [5, 1.6898265817498626, 0.4339800888211807, 0.457936060334673, 0, 500, 1, 6, 10, 0]
  - [6, 1.6898265817498626, 0.4614829149778349, 0.4451048541737775, 0, 600, 1, 6, 10, 0]
  - [7, 1.6898265817498626, 0.40935034044858115, 0.3832463092158879, 0, 700, 1, 6, 10, 0]
  - [8, 1.6898265817498626, 0.419245178906235, 0.4584366999343065, 0, 800, 1, 6, 10, 0]
  - [9, 1.6898265817498626, 0.527979404231481, 0.45203490584020867, 0, 900, 1, 6, 10.01, 0.01]
  - [10, 1.6898265817498626, 0.46731790213081625, 0.48384896062659416, 0, 1000, 1, 6, 10, 0]
  - [11, 1.6898265817498626, 0.617885242574607, 0.5463096825624895, 0, 1100, 1, 6, 10, 0]
  - [12, 1.6898265817498626, 0.5096696976574342, 0.46526374746310534, 0, 1200, 1, 6, 10, 0]
  - [13, 1.6898265817498626, 0.6463458343127282, 0.5019310219212301, 0, 1300, 1, 6, 10, 0]
  - [14, 1.6898265817498626, 0.5442051324226956, 0.5461044271345509, 0, 1400, 1, 6, 10, 0]
  - [15, 1.6898265817498626, 0.5394436196825254, 0.4762220106161261, 0, 1500, 1, 6, 10, 0]
  - [16, 1.6898265817498626, 0.6482045629020639, 0.48816348950847144, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 1.6898265817498626, 0.6578396877816196, 0.5397423739794182, 0, 1700, 1, 6, 10, 0]
  - [18, 1.6898265817498626, 0.5957548939890562, 0.6118343495491688, 0, 1800, 1, 6, 10, 0]
  - [19, 1.6898265817498626, 0.7408047569163378, 0.6507994366438243, 0, 1900, 1, 6, 10, 0]
  - [20, 1.6898265817498626, 0.694393288477305, 0.5853885482838638, 0, 2000, 1, 6, 10, 0]
  - [21, 1.6898265817498626, 0.5872502124836623, 0.5391031802221248, 0, 2100, 1, 6, 10, 0]
  - [22, 1.6898265817498626, 0.7212200119204811, 0.6499575819262091, 0, 2200, 1, 6, 10, 0]
  - [23, 1.6898265817498626, 0.6936346460941839, 0.5896736953589902, 0, 2300, 1, 6, 10, 0]
  - [24, 1.6898265817498626, 0.7212199095677327, 0.6166039858188781, 0, 2400, 1, 6, 10, 0]
  - [25, 1.6898265817498626, 0.7630363064820459, 0.6567831119669595, 0, 2500, 1, 6, 10, 0]
  - [26, 1.6898265817498626, 0.6929035496948274, 0.5989266713605824, 0, 2600, 1, 6, 10, 0]
  - [27, 1.6898265817498626, 0.7180404668734098, 0.5845864067489775, 0, 2700, 2, 6, 10, 0]
  - [28, 1.6898265817498626, 0.6476771610938898, 0.5638336006601828, 0, 2800, 1, 6, 10, 0]
  - [29, 1.6898265817498626, 0.7404321058013578, 0.5430276011926718, 0, 2900, 1, 6, 10, 0]
  - [30, 1.6898265817498626, 0.5414895792671329, 0.5619275214316962, 0, 3000, 1, 6, 10, 0]
  - [31, 1.6898265817498626, 0.7417597400774306, 0.5701752810999853, 0, 3100, 2, 6, 10, 0]
  - [32, 1.6898265817498626, 0.6111691680804955, 0.599585753479279, 0, 3200, 1, 6, 10, 0]
  - [33, 1.6898265817498626, 0.5200618944777833, 0.53272394056562, 0, 3300, 2, 6, 10, 0]
  - [34, 1.6898265817498626, 0.8421716444676125, 0.5985531404515572, 0, 3400, 2, 6, 10, 0]
  - [35, 1.6898265817498626, 0.819320874043508, 0.6268678263317308, 0, 3500, 1, 6, 10, 0]
  - [36, 1.6898265817498626, 0.7234221951598034, 0.6184308154169639, 0, 3600, 2, 6, 10, 0]
  - [37, 1.6898265817498626, 0.7267207193573142, 0.6384702628444748, 0, 3700, 2, 6, 10, 0]
  - [38, 1.6898265817498626, 0.6712255912705265, 0.5932129627420756, 0, 3800, 3, 6, 10, 0]
  - [39, 1.6898265817498626, 0.7542441818321202, 0.619075587915219, 0, 3900, 3, 6, 10, 0]
  - [40, 1.6898265817498626, 0.7729816910041457, 0.6728146355276601, 0, 4000, 4, 6, 10, 0]
  - [41, 1.6898265817498626, 0.7312166363703642, 0.5916189378536597, 0, 4100, 4, 6, 10.01, 0.01]
  - [42, 1.6898265817498626, 0.8510694303173756, 0.6131604522751628, 0, 4200, 4, 6, 10.03, 0.05]
  - [43, 1.6898265817498626, 0.8785154720510531, 0.6979556970704961, 0, 4300, 2, 6, 10.4, 0.38]
  - [44, 1.6898265817498626, 0.7527473675547668, 0.6248361069775731, 0, 4400, 5, 6, 10, 0]
  - [45, 1.6898265817498626, 0.6179777277003946, 0.6381515193637108, 0, 4500, 4, 6, 10, 0]
  - [46, 1.9736728656814215, 0.8068919768860683, 0.5935256786682921, 0, 4633, 4, 6, 10, 0]
  - [47, 1.9736728656814215, 0.6265296862684174, 0.5989886026936219, 0, 4741, 5, 6, 10, 0]
  - [48, 1.9736728656814215, 0.8139839652797556, 0.7111404806749989, 0, 4839, 5, 6, 10, 0]
  - [49, 1.9736728656814215, 0.8055794047862325, 0.6224935750650347, 0, 4900, 3, 6, 10.01, 0.01]
  - [50, 1.9736728656814215, 0.8263359830149767, 0.6554805316058724, 0, 5000, 4, 6, 10, 0]
  - [51, 1.9736728656814215, 0.8073409500228921, 0.6387331806289573, 0, 5100, 4, 6, 10, 0]
  - [52, 1.9736728656814215, 0.7033105163045826, 0.6890663447129703, 0, 5200, 3, 6, 10, 0]
  - [53, 1.9736728656814215, 0.7176127929673355, 0.6755813482834463, 0, 5344, 3, 6, 10, 0]
  - [54, 1.9736728656814215, 0.770800564886386, 0.6495189228472253, 0, 5454, 4, 6, 10, 0]
  - [55, 1.9736728656814215, 0.7751553344600063, 0.6390857575563305, 0, 5533, 2, 6, 10, 0]
  - [56, 1.9736728656814215, 0.9412188593411444, 0.6527967029925835, 0, 5643, 4, 6, 10, 0]
  - [57, 1.9736728656814215, 0.8073605838459824, 0.6041640872201214, 0, 5729, 5, 6, 10, 0]
  - [58, 1.9736728656814215, 0.7390112058004101, 0.6522882121835634, 0, 5800, 6, 6, 10, 0]
  - [59, 1.9736728656814215, 0.7209181751479268, 0.6554244902609986, 0, 5900, 4, 6, 10, 0]
  - [60, 1.9736728656814215, 0.7477896628081595, 0.6025339096978304, 0, 6000, 5, 6, 10, 0]
  - [61, 2.0820697018369665, 0.7485787829463658, 0.662227172071403, 0, 6175, 4, 6, 10, 0]
  - [62, 2.0820697018369665, 0.7374941298342387, 0.6067693859596498, 0, 6244, 4, 6, 10, 0]
  - [63, 2.0820697018369665, 0.867135426806546, 0.6632135555392807, 0, 6331, 4, 6, 10, 0]
  - [64, 2.0820697018369665, 0.47440697914351887, 0.5312219961437881, 0, 6400, 3, 6, 10, 0]
  - [65, 2.0820697018369665, 0.5346075593982824, 0.5816019199326085, 0, 6500, 2, 6, 10, 0]
  - [66, 2.0820697018369665, 0.6014739502046113, 0.5956721126050081, 0, 6600, 2, 6, 10, 0]
  - [67, 2.0820697018369665, 0.5072347687080879, 0.599698186538828, 0, 6700, 1, 6, 10, 0]
  - [68, 2.0820697018369665, 0.6234214746784777, 0.6024360742493267, 0, 6800, 1, 6, 10, 0]
  - [69, 2.0820697018369665, 0.6099827991746397, 0.5994805427027172, 0, 6900, 1, 6, 10, 0]
  - [70, 2.0820697018369665, 0.6058627368384614, 0.6618539587372622, 0, 7000, 2, 6, 10.01, 0.01]
  - [71, 2.0820697018369665, 0.5477548571338338, 0.541103866174903, 0, 7100, 2, 6, 10, 0]
  - [72, 2.0820697018369665, 0.6279265781341246, 0.5910056355376084, 0, 7200, 3, 6, 10, 0]
  - [73, 2.0820697018369665, 0.5228672508865627, 0.5257201012370215, 0, 7300, 3, 6, 10, 0]
  - [74, 2.0820697018369665, 0.5180276228396647, 0.44092110741286344, 0, 7400, 3, 6, 10, 0]
  - [75, 2.0820697018369665, 0.45834111679431966, 0.44108578295625184, 0, 7500, 2, 6, 10, 0]
  - [76, 2.0820697018369665, 0.46244164309957836, 0.371607665058648, 0, 7600, 2, 6, 10.01, 0.01]
  - [77, 2.0820697018369665, 0.5319869586374458, 0.43664046917207955, 0, 7700, 2, 6, 10.02, 0.02]
  - [78, 2.0820697018369665, 0.6122124459501445, 0.5094307797699236, 0, 7846, 2, 6, 10, 0]
  - [79, 2.0820697018369665, 0.6472153361149913, 0.5725722349560773, 0, 7900, 2, 6, 10, 0]
  - [80, 2.0820697018369665, 0.6987491051678464, 0.5706228858623887, 0, 8000, 2, 6, 10, 0]
  - [81, 2.0820697018369665, 0.7626478379372459, 0.6535881659050197, 0, 8100, 2, 6, 10, 0]
  - [82, 2.0820697018369665, 0.7789109064930728, 0.6258918947157186, 0, 8200, 2, 6, 10, 0]
  - [83, 2.0820697018369665, 0.7134109668364428, 0.6380883243120602, 0, 8300, 2, 6, 10, 0]
  - [84, 2.0820697018369665, 1.0209290435022564, 0.6766390516125742, 0, 8400, 2, 6, 10, 0]
  - [85, 2.0820697018369665, 1.049810549302029, 0.6120306155913245, 0, 8500, 1, 6, 10, 0]
  - [86, 2.0820697018369665, 0.9074129829841238, 0.7078096034114392, 0, 8600, 2, 6, 10.01, 0.01]
  - [87, 2.0820697018369665, 0.8999689466411328, 0.6619986721737843, 0, 8700, 1, 6, 10, 0]
  - [88, 2.0820697018369665, 0.9137650432736278, 0.6646583478390802, 0, 8800, 2, 6, 10, 0]
  - [89, 2.0820697018369665, 0.5278398607180567, 0.6004603724608468, 0, 8900, 2, 6, 10, 0]
  - [90, 2.0820697018369665, 0.7870237142904375, 0.6493933568886591, 0, 9000, 1, 6, 10, 0]
  - [91, 2.0820697018369665, 0.7143717611347498, 0.6784184190332888, 0, 9100, 2, 6, 10, 0]
  - [92, 2.0820697018369665, 0.7911055245604536, 0.6284994266941335, 0, 9200, 1, 6, 10, 0]
  - [93, 2.0820697018369665, 0.8239473117226592, 0.6799805607715553, 0, 9300, 2, 6, 10, 0]
  - [94, 2.0820697018369665, 0.976907327104849, 0.6704053690498865, 0, 9400, 2, 6, 10, 0]
  - [95, 2.0820697018369665, 0.849295120150764, 0.7210085316908954, 0, 9500, 2, 6, 10, 0]
  - [96, 2.0820697018369665, 0.7907037831377957, 0.6183671199018362, 0, 9600, 2, 6, 10, 0]
  - [97, 2.0820697018369665, 0.7722111994252494, 0.6641700973211913, 0, 9700, 2, 6, 10, 0]
  - [98, 2.0820697018369665, 0.7017521324906895, 0.6454359230887466, 0, 9800, 2, 6, 10, 0]
  - [99, 2.0820697018369665, 0.7833528972576969, 0.6285448362690629, 0, 9900, 2, 6, 10, 0]
# checksum 61c773b0dd4b059e
