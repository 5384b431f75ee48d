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

rng: 6075042932466803556 4702092865421461365 2236929151315117892 17958790272893652943 6007455349519669266 15100745064608409941 12401499683046382208 12527180116080085722 12149493947221777812 8120880555251535841 10303473412803500687 2383405891570494830 1103388423279642312 3498767275435667480 13387145575804664001 13167057402429185701 10938559176677739128 7689019588721087435 10291299693768847048 12759127604582393280 14614878578479982311 12630917462733237686 14417562218710013342 8655823561100298665 2794381884502209247 7655684157131107835 11245119473957359296 16684587052993982321 10345936568035358625 16172200871093361087 14400456900459084321 2121118317334915044 9422839258663619557 3213854754879967210 5588750862593211358 8484531274387870051 7484632291656444941 4706942703955592351 4710465615915161226 10193070654002392334 3685023388389428576 5497210166967660182 7430742613155470336 908983525765484245 15822493020676653086 893203110524359483 1528792749919668049 15158915529085934154 5768156720094888271 14240364885831246924 2171390177271042373 3844235152799781285 11729315143319439869 15137282024350540207 17410607544400001314 1251373175487182904 11141227298547634436 644087429094859549 13415701027544465813 5490742078690212539 13239010268125574778 6276188451562002217 9611489608402764435 18161193880458921795 2154581080230648078 1499602393823157395 13380474937737118904 4165508500223096983 13166314773919256204 7961802142944142168 8886454322221386712 12680568881178465989 4001657791837155119 16030542921019487551 3948697906480175404 11082345103424034410 11045975824754684944 17671196779753957205 13118856546195611753 9342675378411587073 2445655837707250255 10861686101004462223 13400940687687539747 13331653967240583075 5819027333449784763 11145688576880947722 10331399644646633606 3151194984723774105 2574594732442245938 16462110942342846205 7011234614682183073 16269222050403650188 11644154474844557383 830351374855692373 2773214333869929053 9568602552462971643 915867435071596537 17715766845299037252 6454907545957156459 1326960915871542438 14944743492013305627 6170473591364629805 10267377810964816479 9856055895476044427 11070671406573581370 5436087505943559905 16057351122695344140 8185671446745153887 16450199140031463482 17297815117817332837 7301671119734168601 10113907382058360504 5995722775329243130 4927171231651677098 7448545371656742159 3044759959363454751 2423384416756277238 14068045230392539074 8574067903069325708 6608467820906337450 9944475895577921585 12844266603211445342 529278951631250717 4652470402370952090 10313035009840854281 13358724734312133700 12604303970104568133 14023369379660080191 1729791584538873015 9331922010541777936 9497453337464927932 12302461332550644305 15813999722176082589 18319335509268421887 15254432385180595688 15122842675610484777 2641625241643745656 16098245324192526139 10598927861188131138 552712122989431188 12964081407554153397 17921911891453208014 7616767462980475315 6903263744688944595 11805824470021705149 15350355787847782615 9034145248468298207 15113473668148294648 9076788380767851583 14402745312773898842 3734944908998098967 4652975916279551052 4783034958539772468 16838076825222032297 9327774722921437684 2816140640594814845 10131825800478397816 16325195105985157389 10642924677384522193 1129311958920727694 3710482431088546031 16347027713418791625 10380468725980648327 4458752710243340002 13142090624490014194 8430713268354535951 11255918287889675381 2914120253873985222 4215454180206171571 5359672178635424897 569304627307509467 15141805848607938389 6283891878386796252 5331011933982980821 14031157549508785244 1741245367319389696 13134880253330389063 282561891089241653 9764363520953850709 1281908306146557152 14920592082357457846 4000646781284716120 4015703177623920479 931367061288009195 9419638257201978079 10595612025712948053 528747158035995162 4245321875361476409 10485129614385543302 14817435526159286532 2963993828820965646 12434114909284750458 10880462841605768579 7933114608687813408 12390111560840132183 15501982099193774580 17889206718987293330 4106443028866667895 8141640035944116845 685353622774584233 13916893187556124113 12679037299358975147 14301707922479837797 14347184301654327910 15827903034214381935 11982454310127698648 3048026411118194260 12475076622201198364 1271651022428050074 6052721206451710594 14157827530983143775 10576592159062763278 5511278865415398068 7337618008615429126 1811095710479421143 10105376852861898016 18225038276273653811 5497130674303139665 11006920837018703659 14477613174853751446 15047786453059472386 13559829094002041415 9510679728913632153 6174721144501892727 14797431957582586867 5714827917564831922 9178197611536912138 14820815029475877087 8519618416121098346 13372685946766107891 16196707375923158040 4683387732852514206 11140066115905216946 11864400541324285702 6024107295218133913 17553890801178174175 8395280444210466753 15129674881379820464 2426676265626641833 12258519112893608603 7598994683691208384 5376583742683768166 7102963757154033 7050032689353807165 14642776243204497887 11579962311123830837 6255995823433155244 12878505322278919663 1916553702883919350 7861935792467880514 2192565313736116311 15883576984604424378 15387896744624572348 4080508298460108748 1199526631047010056 5729670082486790004 18097944297818229632 3023459283741845437 5403970018146690992 8019753417461174463 15997719027331416005 12943928324117281830 6591104617279492927 1043896254821453706 5076675334900471902 4128860718731301574 16306191148625970374 6423881574932154745 13023723168577064239 11311014785615533068 879468942237346504 15811787355748341823 7248172609074233681 11552559627002413075 16155862079039254521 13678980111150693221 14679711727536211806 2953228283677224478 11395752384503485245 47388082274199917 14963353811624768103 4147046375148204093 9986125330371977499 15218394810279859329 88124023816563550 5513976575814965919 17469640153674388230 14387104536710565627 1004478960794458853 7769948810645482376 11604877319584876684 9419519217833345104 7111324056239151035 4279716530824822487 940859688927317105 18367628729736924524 5020839552344692944 16289472103920709764 16531249469309635725 18377221292414920716 573231593077287691 3468996594198899614 13158678127894440108 16699370065254266382 180214268553980606 14327037734809633704 147967516940140408 2958117955106581753 15778623280175348062 11559190219449103439 914296289874569303 676636072914376399 283
next_genome_id: 10100
next_species_id: 33
threshold: 6
innovations:
  next_node: 12
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 18], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 16], [1, 11, 21], [2, 5, 2], [2, 6, 7], [2, 7, 23], [2, 8, 12], [2, 10, 19], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 7, 17], [7, 6, 11], [8, 6, 13], [9, 6, 15], [10, 5, 20], [11, 6, 22]]
  splits: [[0, 6, 9], [1, 6, 11], [2, 5, 10], [2, 6, 8], [3, 6, 7]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4497169872270899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9840338438490873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5528727514749885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2559931740033682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9085701279171507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5352217550556966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6453870902323686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7937633259218859, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9119894024516153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9036918080146561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9373081107395989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5695793574739965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.966435601919813, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7735214516186326, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9234534482547028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2748678607224284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9764668954814635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.3900749047521486, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.621675751158771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7422799752862281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31529294497188465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7890145930378312, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.44636986980675203, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4614698513209414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1385579472734637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9062154142384204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4967686057674663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6153934522178528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635613156140739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6177976777895438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.49777315296399827, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.473954466121137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.586589876607804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4417269778928623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1705935679444046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0389814157867965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.485378421240071, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.1100986536847388, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.4294031939791618, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0978838993583393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5004486890190916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2555385742168212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6717059237959158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.646649134181504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5708749376875386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0234978937380623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.910599443072401, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3989370666192374, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7456895288439864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6438713981745177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.732553292440606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34587317651870436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8878189626882964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0774783775112593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2347402920369586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.5661364935371642, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0979305160154107, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8879302213865037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9062154142384204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3092012818989707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6523958739976274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.186756451200984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0437314599971983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.538628305830258, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.685304641166059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.805102658944703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5932312694606392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.341473192304012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5355238397601468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5037608921542756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0409647000035325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45915317441167625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.807729622858498, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.0781707470395678, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9119894024516153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9577946937390871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1227091725010463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.071803101986616, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.889698062282881, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6032903979563264, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.997906388010158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3488147109751782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.230429483281493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1089104255717963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5244246177313285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2475646942718772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.057306386250246755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42564125259003194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.649922560308136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.099376944152417, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.44912020358309945, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1824474612554363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1964131251677657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9569783804905216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34587317651870436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.230429483281493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0774783775112593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6437229635817028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.6853128567607082, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.266932613760077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3488147109751782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.157634180968933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.494568102305025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6241445564096526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1939788058351548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4967686057674663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5355238397601468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8453522355657485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.49777315296399827, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8390270238127048, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.473954466121137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.586589876607804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1705935679444046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0389814157867965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.485378421240071, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3608052912257956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.939976575504651, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.07926685436182497, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.4294031939791618, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7549240681230293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9756992484401976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16076367696467275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9794230134769422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1036920256131983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6665621100955191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1251880062183206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9867108308570098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.5068866732055115, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3805554037098635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6320612438979216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.399845175046272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3977200893658277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7996101120711956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7790048245194705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.241072034488311, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4921949819235594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6332018849519518, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.825228422823726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6650224572790431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0937302648163434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5355238397601468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45915317441167625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.0781707470395678, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.798459279493841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9915616659723165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7214351329573417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3092012818989707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6723440889412063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1682466671405656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.353683220742178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.361414978582026, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7581912794182276, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9577946937390871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1663346553944414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.849425633885624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.2026569261908309, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.11596839128594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1449492336438365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.012810422500142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7765089502951249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.907786138078843, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7410598451459438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3488147109751782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.708956337277246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.494568102305025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7683190679603865, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.956514943466245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37379672433539834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3488147109751782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3977200893658277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3080690339023928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.352824512076166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.039804771951173, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3731749129683872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4663025346207903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6717059237959158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6883192111639801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5600427046377814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.071803101986616, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0332754236390396, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4941030500163675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2255551550009636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3092012818989707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9895249888738686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.494568102305025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3983660838937052, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1848366926881444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0289343499457604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0231547542987771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1455715501171273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.656109486659546, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.872441552400433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.267796906309317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.012810422500142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7658659005536146, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.050730832399178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4504967677817177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9192778749009805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.774783105850434, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5099839789976537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4539467253668268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.913980400592109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1682466671405656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6437229635817028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33654476338135186, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5182909849651224, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5099839789976537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.622084231676589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.41898118850799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34587317651870436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.223762746871803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.014615167269156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.939976575504651, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.7156996927607796, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.684407548735025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3658132031550292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.934632934420296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6320612438979216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.399845175046272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3506777025680113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2600087755603386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2784952794198078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6437229635817028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.49546564980433, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9813520217756864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3488147109751782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5443453378737453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0234978937380623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.521662627502501, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.20958252154979462, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.684407548735025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3658132031550292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9815422638183218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.399845175046272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7375995172605676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5284899802630729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6995635094230985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.05551341492975718, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.977713501914042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8768476640404619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3488147109751782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.230429483281493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21286439123916734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6877432656166573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.008173142320456295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1705935679444046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34587317651870436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.569815442868903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1108296516827156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.331057508418753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0889870669517758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.317683879798427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1227091725010463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.879369560441462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3588440709640315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06832196815037372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15412284653442587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7181972523671054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5323275865121062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.966435601919813, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.725798560552636, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.5530423113150607, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.49403538179266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5649587670174063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3488147109751782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.186756451200984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0437314599971983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.029264886146811, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19490900855532656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.863495488634051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4840625315430502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.230429483281493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006366549568702862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.939976575504651, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.1100986536847388, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.13569479423594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8212063163421046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35360163043791015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5014330335383943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0663355418464442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1684155988808989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.027963850327138218, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6421964667039126, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9523591165549137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38655548305178544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.875573890127867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6595327467898828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.071803101986616, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4712084572089981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9705542574380743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3774555969310454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9716281338148345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.615253855730699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -6.083034623755913, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3989370666192374, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.348363700066147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2018566373274417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.567442201844557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3774555969310454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8533442469650383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.523645724785803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1684155988808989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3635420547555561, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.41181012498982145, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6658075239829875, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.551443800638237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2546361395792582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9447815019520833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.019256304645208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7958187445086435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45915317441167625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.29602913793093, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.0781707470395678, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.24289825576132582, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4551144831625535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36267845953246997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.013598444274914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1682466671405656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.032133620382615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.4054542472652741, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8923937708488439, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4763018125209912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8011522863252227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7024995109968857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.185767953134521, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0663355418464442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.733351582853169, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.027963850327138218, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.1839098790039129, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1565702469981147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1385579472734637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7280162635678373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7422799752862281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3481670714855971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.36953078568486547, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.44636986980675203, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8927705637328536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5099839789976537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0774783775112593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6437229635817028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.432364809426559, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.10466019491692068, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5972316674238685, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.850390269936867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6237304647087125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8533442469650383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22348952276884507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1684155988808989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.202073635775466, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3989370666192374, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.4484375066429642, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8490654822538866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3774555969310454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0356712970706614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0234978937380623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.363506487530484, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5182909849651224, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.308721378647997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.796166161459361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.012810422500142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.3422812558308757, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.684407548735025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6320612438979216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.399845175046272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7689355984804928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5284899802630729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6437229635817028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6658075239829875, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9119894024516153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0883353726700664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4257253902400855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3436024566845868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1227091725010463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.26078084504758114, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.4020168201591923, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6439167223907982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2449533986351644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.622084231676589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.629518981302522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0389814157867965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.598553904266368, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.544308511437905, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5099839789976537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3809234089167717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7409071222270027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8533442469650383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3779204940351064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1684155988808989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.49777315296399827, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7836928092255324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27478687957672393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1682466671405656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9325972448169333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.55351498481008, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.8288610079695564, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5182909849651224, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5974341753796066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8437800717251736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6440546503205555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2735483492734219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1983433205774991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2255551550009636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3092012818989707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7770511266551771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27478687957672393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.186756451200984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9764668954814635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.598147118776469, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2544245007530461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3977200893658277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7790048245194705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.241072034488311, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.4752963698441852, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5467635495186887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9062154142384204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4967686057674663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9600343958044193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.340915839055697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.494568102305025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.252276332354097, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6237304647087125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7770511266551771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8533442469650383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42564125259003194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6450905237247697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.361414978582026, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6758124957038258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3403533845317175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3092012818989707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7770511266551771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635613156140739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1326445908754068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.361414978582026, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7855367914418055, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.6595886047843535, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868711449180386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4053374503643834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0930705611103793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.26578376405765064, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.567442201844557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9705542574380743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45915317441167625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.0781707470395678, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.941639420134853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.945704366383032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8251909489875464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3977200893658277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47514772879448886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.338446409683168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.4752963698441852, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.15785144240284296, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5099839789976537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8734662682219467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1682466671405656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9764668954814635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5182909849651224, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.684407548735025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0148973899591285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3805554037098635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6320612438979216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.399845175046272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3506777025680113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5725756316007785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7457156522402291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.4475929762539887, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.44636986980675203, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4489358269552042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9062154142384204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4881257462378947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6410835263897374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7554422959845423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7274677164133718, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4921949819235594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3658132031550292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3805554037098635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6650224572790431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3506777025680113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5326302224139674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.737054503561911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6437229635817028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.3438748336600725, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.266923948907218, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.473954466121137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35360163043791015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.268889409644935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0389814157867965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.939976575504651, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.1100986536847388, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.2884413478063577, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9119894024516153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.268802221949055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.3364838499603764, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.7556277446255484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6990838564254584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4504967677817177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0774783775112593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9841477295065484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2928322947591938, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5748416932348084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6272758425610581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2544245007530461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.085967708709009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3977200893658277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3392301554932853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.366883037001029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4695083251536545, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.2664828942950226, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.13810085960841634, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9705542574380743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6585323860649981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6453870902323686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.071803101986616, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0332754236390396, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26869858473780717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.648229293170013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8921202229885346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.094261157686566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2229870784072232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1682466671405656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7903809297722243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.260588904523336, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5182909849651224, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1884234420836917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44490769051228474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0774783775112593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6437229635817028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.1190838968063572, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07990704552430028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8002087943360485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6237304647087125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6461021956842274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27478687957672393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1682466671405656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3571069252560712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.476335598346815, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6658075239829875, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4921949819235594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636283294126732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.675472848762009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6650224572790431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0640445354660377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27478687957672393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4791077708676912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9764668954814635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.0781707470395678, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8586616941383192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4207870742827327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7013461508657142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6980705967717433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7691356449066207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5872517690962769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5967256676679134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.844753067154588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4967686057674663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6410835263897374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635613156140739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.769305502486858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.49777315296399827, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1958157716330433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8130949553281122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0602979882755146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0125436775333598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5927296333356464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7422799752862281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.48763203461852067, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6742592959157425, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.473954466121137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.586589876607804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1207633577670189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.828681115498146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0389814157867965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0493217383974587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635613156140739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1326445908754068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.1100986536847388, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.3008411510203413, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8547023246451149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.836347809523441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3488147109751782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8557474842205325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45055634049514026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.494568102305025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.21532929652042043, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0332754236390396, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.473954466121137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.586589876607804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.622084231676589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1705935679444046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0389814157867965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.496542346349916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.645960610399029, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.1100986536847388, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.4294031939791618, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.610432152082434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4464879109117588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5678114016975333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34587317651870436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635613156140739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6437229635817028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.001371029274622515, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7308238252841965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.546110980804073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0686613666116447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2469727383193019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1455715501171273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.836236474176935, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2544245007530461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.548913667460383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5647249189110488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.5195501544183126, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2404080283349791, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.058787743723858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0643129971846554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2788082507834204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5764941347825703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17199012917334056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7635613156140739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18145390573117703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.49777315296399827, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.991756490889996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40809647454221654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1381687009385166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9253022545345206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3643596252159843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.494568102305025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.761728643390372, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8976884059255087, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9423775524465263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.997906388010158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5831357258152208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1663346553944414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34587317651870436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2444921812164633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0774783775112593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1455715501171273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.5211935990051054, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7088588923529284, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2583356118273263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7922801038441101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.05937829074057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9577946937390871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.969649221850471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7033830059087389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7775017128411337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7953769933121146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.966435601919813, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4921949819235594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030550618667736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8960900934585319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.230363305492975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7527223856661857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8953055421127314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6007323194988539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45915317441167625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.724601180551648, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -1.2070293521870192, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0499213852018334, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.888017749750835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9481551737880234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.530153813833075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9739378762468616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.359471484828254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.679002833740979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.012810422500142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1682466671405656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9739703030276895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.5182909849651224, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.744620023615385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.13297607818394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1705025161380176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4967686057674663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6193383358306084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15468636067407177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9198219572402926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -7.223664286595718, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.4752963698441852, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9141617572780839, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 20
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9987
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.8874505247742195, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.886894532103033, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0903654219513084, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.202039763411419, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.17437836466311, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7455885010981105, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.224744604750455, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.186756451200984, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.12849723531982704, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -8, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: -0.7262914106576823, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -0.2684411181720734, enabled: true}
  - id: 32
    best_fitness: 0.0007322387894023608
    last_improved: 98
    created: 98
    members: [10033, 10047, 10078]
    representative:
      id: 9989
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.684407548735025, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6339430192742062, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.49741282369189, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5897409347985195, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8786986085290487, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.18489839929896035, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.4272772194709855, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.25436681440445535, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8310928337731319, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6134996064502116, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: -0.9912495454508715, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -0.25148940607463205, enabled: true}
champion:
  fitness: 10
  generation: 20
  genome:
    id: 2019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7287757961213237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37975248927344746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3590817444132526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11392677580421182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9052221133079028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18396204196090832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25277410941527856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09950352833431708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7897086872642483, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: -3.277402082927673, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.6269827468546658, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.654500831666248, enabled: true}
history:
  - [0, 1.5216870673997651, 0.020013559393106797, 0.15611489952866642, 0, 64, 1, 6, 10, 0]
  - [1, 5.416476272340697, 0.09023123487696937, 0.5872839167642574, 0, 198, 1, 6, 10, 0]
  - [2, 5.416476272340697, 0.059889460785513285, 0.5393677026943786, 0, 200, 1, 6, 10, 0]
  - [3, 5.416476272340697, 0.09246417420379062, 0.6568995468968017, 0, 300, 1, 6, 10, 0]
  - [4, 5.416476272340697, 0.054164762723457445, 0.5389325844365027, 0, 400, 1, 6, 10, 0]
  - [5, 5.416476272340697, 0.05431892592934109, 0.5389192731788196, 0, 500, 2, 6, 10, 0]
  - [6, 5.416476272340697, 0.05495607892626366, 0.5389094037655081, 0, 600, 1, 6, 10, 0]
  - [7, 5.416476272340697, 0.054174070144943645, 0.5389316569612843, 0, 700, 1, 6, 10, 0]
  - [8, 5.416476272340697, 0.10508743953778689, 0.7002932713523671, 0, 800, 1, 6, 10, 0]
  - [9, 5.416476272340697, 0.095230140432444, 0.6082368128592616, 0, 900, 2, 6, 10, 0]
  - [10, 5.416476272340697, 0.13745345936730824, 0.8078738810581457, 0, 1000, 1, 6, 10, 0]
  - [11, 5.416476272340697, 0.07052970862901276, 0.5478349272510095, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 5.416476272340697, 0.06734898907328994, 0.5526555801291867, 0, 1200, 1, 6, 9.95, 0.04]
  - [13, 5.416476272340697, 0.08119016860307529, 0.5680673387216124, 0, 1300, 1, 6, 9.8, 0.03]
  - [14, 6.275147219254179, 0.20480543147053942, 1.0264614090430542, 0, 1455, 2, 6, 9.87, 0.09]
  - [15, 6.275147219254179, 0.07912293054227777, 0.635147442051784, 0, 1500, 3, 6, 9.95, 0.15]
  - [16, 6.275147219254179, 0.10299202779902009, 0.6490340393186467, 0, 1600, 1, 6, 9.74, 0.02]
  - [17, 6.275147219254179, 0.13676659725656115, 0.7210711924702199, 0, 1700, 2, 6, 9.81, 0.07]
  - [18, 6.275147219254179, 0.2938046547046188, 1.057912269080655, 0, 1800, 1, 6, 9.81, 0.09]
  - [19, 9.98606657819619, 0.6138048111329067, 1.6775988458557813, 0, 1962, 1, 6, 9.98, 0.23]
  - [20, 10, 0.8350336193205529, 2.0457899960416155, 0, 2019, 2, 6, 10.2, 0.44]
  - [21, 10, 0.918095967336737, 2.006927322490813, 0, 2100, 1, 6, 10.63, 0.71]
  - [22, 10, 1.3057736209948612, 2.0868607263309507, 0, 2200, 2, 6, 10.84, 0.79]
  - [23, 10, 0.9991704204763575, 2.0368686359730104, 0, 2300, 1, 6, 10.03, 0.43]
  - [24, 10, 1.1408131082844275, 2.517632763562975, 0, 2400, 1, 6, 10.38, 0.57]
  - [25, 10, 0.7867285816265205, 1.994414396540315, 0, 2500, 2, 6, 10.12, 0.47]
  - [26, 10, 1.2493917374135708, 2.2649904077390537, 0, 2600, 2, 6, 10.77, 0.7]
  - [27, 10, 0.8953199750474097, 2.008404042641849, 0, 2700, 2, 6, 10.88, 0.86]
  - [28, 10, 0.9781255859428002, 2.218080569852324, 0, 2800, 3, 6, 11.12, 0.98]
  - [29, 10, 0.9908245077139273, 2.036546635366167, 0, 2900, 3, 6, 11.2, 1]
  - [30, 10, 1.0892852052443032, 2.1577680051922234, 0, 3000, 2, 6, 11.28, 1]
  - [31, 10, 1.5676529472534395, 2.3728975565027377, 0, 3100, 2, 6, 11.27, 1]
  - [32, 10, 1.794394511567317, 2.7264360155319505, 0, 3200, 3, 6, 11.15, 1]
  - [33, 10, 1.5990764266338722, 2.402054580924312, 0, 3300, 2, 6, 11.08, 1]
  - [34, 10, 1.1343619973231647, 2.196612607948895, 0, 3400, 2, 6, 11.17, 1]
  - [35, 10, 1.0432669108147854, 2.2956427413071454, 0, 3500, 2, 6, 11.16, 1]
  - [36, 10, 1.5888871127418647, 2.6392558682785685, 0, 3600, 2, 6, 11.13, 1]
  - [37, 10, 1.5122607714889378, 2.5652205748533077, 0, 3700, 2, 6, 11.25, 1]
  - [38, 10, 1.8063462326752926, 2.824257815286954, 0, 3800, 2, 6, 11.03, 1]
  - [39, 10, 1.6634856744578377, 2.7576002546673837, 0, 3900, 2, 6, 11.03, 1]
  - [40, 10, 1.4582096611380226, 2.4914828570605163, 0, 4000, 2, 6, 10.94, 1]
  - [41, 10, 1.344579045521933, 2.4323871140554676, 0, 4100, 2, 6, 10.6, 1]
  - [42, 10, 1.328889959061636, 2.595562874586226, 0, 4200, 3, 6, 10.9, 1]
  - [43, 10, 1.7342995095900249, 2.9054928944807235, 0, 4300, 4, 6, 11.01, 1]
  - [44, 10, 1.5008595159548532, 2.611758992036067, 0, 4400, 2, 6, 10.95, 1]
  - [45, 10, 1.603114548322458, 2.596195264220455, 0, 4500, 3, 6, 10.75, 1]
  - [46, 10, 1.886638270710081, 2.9277848116289285, 0, 4600, 3, 6, 11.25, 1]
  - [47, 10, 2.3011260027570803, 3.0313106404229764, 0, 4700, 4, 6, 11.38, 1]
  - [48, 10, 2.4325527166986354, 3.2342898797960946, 0, 4800, 3, 6, 11.52, 1]
  - [49, 10, 2.6703360259615914, 3.389355325533202, 0, 4900, 3, 6, 11.45, 1]
  - [50, 10, 2.8341552956205684, 3.609449832913123, 0, 5000, 2, 6, 11.58, 1]
  - [51, 10, 2.496915341091426, 3.48583939635886, 0, 5100, 3, 6, 11.3, 1]
  - [52, 10, 2.9548633553202723, 3.5392652529766, 0, 5200, 3, 6, 11.58, 1]
  - [53, 10, 1.9237404992164375, 3.0454504230573107, 0, 5300, 3, 6, 11.39, 1]
  - [54, 10, 2.3129670306142542, 3.335448549403782, 0, 5400, 2, 6, 11.61, 1]
  - [55, 10, 2.136718737190849, 2.9742616191321214, 0, 5500, 3, 6, 11.74, 1]
  - [56, 10, 3.685787913118783, 3.7970275031813254, 0, 5600, 1, 6, 12, 1]
  - [57, 10, 2.8651322283164156, 3.7115571076599307, 0, 5700, 1, 6, 12, 1]
  - [58, 10, 3.0698188594098856, 3.8921860080881774, 0, 5800, 2, 6, 12.01, 1]
  - [59, 10, 2.9169675382540627, 3.830444361212204, 0, 5900, 2, 6, 12, 1]
  - [60, 10, 2.6780234834584444, 3.5914678009097045, 0, 6000, 1, 6, 12, 1]
  - [61, 10, 3.6319239404447194, 3.888461253462348, 0, 6100, 1, 6, 12, 1]
  - [62, 10, 3.5177460382541335, 4.1661367404294865, 0, 6200, 1, 6, 12, 1]
  - [63, 10, 2.75200132944279, 3.570972950725613, 0, 6300, 2, 6, 12, 1]
  - [64, 10, 2.5664617991776453, 3.438489284858958, 0, 6400, 3, 6, 12, 1]
  - [65, 10, 2.449756776572288, 3.422905533272249, 0, 6500, 2, 6, 12.01, 1.01]
  - [66, 10, 2.147831200792288, 3.34739387323431, 0, 6600, 2, 6, 12, 1]
  - [67, 10, 2.468490464009694, 3.2942094609459045, 0, 6700, 2, 6, 12, 1]
  - [68, 10, 2.34871679006981, 3.347329381071451, 0, 6800, 2, 6, 12, 1]
  - [69, 10, 2.948694590615649, 3.7827551629239937, 0, 6900, 2, 6, 12, 1]
  - [70, 10, 3.1895718134538615, 3.7397164430753165, 0, 7000, 2, 6, 12, 1]
  - [71, 10, 3.7450835753854266, 3.9735738296719667, 0, 7100, 1, 6, 12, 1]
  - [72, 10, 2.8433428387537303, 3.7523206557787216, 0, 7200, 1, 6, 12, 1]
  - [73, 10, 2.3717338888297106, 3.546024009885025, 0, 7300, 2, 6, 12, 1]
  - [74, 10, 4.009874522341658, 4.145873510751706, 0, 7400, 2, 6, 12.01, 1.01]
  - [75, 10, 3.438064744267986, 4.054868190484976, 0, 7500, 4, 6, 12.08, 1.09]
  - [76, 10, 4.520146009270601, 4.182616128990321, 0, 7600, 2, 6, 12, 1]
  - [77, 10, 4.044687148160171, 4.0358338125283515, 0, 7700, 2, 6, 12, 1]
  - [78, 10, 2.9830264244824507, 3.907995418994816, 0, 7800, 1, 6, 12, 1]
  - [79, 10, 3.7277891249113395, 3.9597305174379467, 0, 7900, 1, 6, 12, 1]
  - [80, 10, 2.864827265085, 3.8284248152178044, 0, 8000, 2, 6, 12, 1]
  - [81, 10, 3.054648251259863, 3.651708654998823, 0, 8100, 1, 6, 12.01, 1]
  - [82, 10, 3.397341188008279, 3.871946311005835, 0, 8200, 1, 6, 12, 1]
  - [83, 10, 2.322623761533026, 3.517087216864977, 0, 8300, 2, 6, 12, 1]
  - [84, 10, 2.7357525097658946, 3.880961520980671, 0, 8400, 3, 6, 12, 1]
  - [85, 10, 3.7173795579353315, 3.8535785423364484, 0, 8500, 1, 6, 12, 1]
  - [86, 10, 3.835898693243924, 3.8426348552553815, 0, 8600, 2, 6, 12, 1]
  - [87, 10, 2.52572451931389, 3.593092815254303, 0, 8700, 2, 6, 12, 1]
  - [88, 10, 3.326746089442037, 3.919627986941883, 0, 8800, 2, 6, 12, 1]
  - [89, 10, 3.3234441562232515, 4.016467491847668, 0, 8900, 2, 6, 12.01, 1]
  - [90, 10, 3.23127213754014, 3.9566935534087393, 0, 9000, 2, 6, 12, 1]
  - [91, 10, 3.0031104869509586, 3.93708061690795, 0, 9100, 2, 6, 12, 1]
  - [92, 10, 2.85257209430098, 3.6015864516564253, 0, 9200, 3, 6, 12, 1]
  - [93, 10, 2.8887490895835026, 3.7405406231949447, 0, 9300, 2, 6, 12, 1]
  - [94, 10, 2.530415329000405, 3.412569713364013, 0, 9400, 3, 6, 12, 1]
  - [95, 10, 2.7711154505304187, 3.621810308474042, 0, 9500, 2, 6, 12, 1]
  - [96, 10, 2.821152436674069, 3.7558557345230956, 0, 9600, 2, 6, 12, 1]
  - [97, 10, 3.7297193010753973, 4.161823998152146, 0, 9700, 2, 6, 12, 1]
  - [98, 10, 3.7498318295458706, 3.959973624004329, 0, 9800, 2, 6, 12, 1]
  - [99, 10, 3.956650743980961, 4.12634943596438, 0, 9900, 2, 6, 12, 1]
# checksum fnv1a64 58aa56c6dff888fb
