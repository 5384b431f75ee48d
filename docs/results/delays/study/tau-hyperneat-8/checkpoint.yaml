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

rng: 17407639918058535505 4809240800889271896 14044848376444765631 9919607097272292567 12090400566430616921 11804517077347535522 5293073848615284694 9956881613897991520 5899350041004485143 5389760812269521386 12476858655896340498 16126470447196759198 8321278625933326334 4760508662815470952 10274328188675202192 2771571777255407244 11696786216712518707 6950606258626518198 7288358972185176929 14226297860293783308 11704311191665296813 7350276273470523372 17107075589384284113 12569016493889626720 6375361409315382457 5114114895372101967 2806778433246166658 9936165871568350336 5193661228477549868 8416593273943991819 10191504622476014981 5961928703243319855 17686732069142991802 13192095413577200162 16050212269177032386 3894911226157283263 11867996097218959267 10086622060532827620 9983714016072478162 16092826683453849374 16620289885590622457 10277732971149248638 13704223784957231590 8497774318875906726 3154439612572778727 15544277810033973509 10936917246886401936 2589801284685182265 4208065149732665872 15380282910897808182 16664195589906168769 953024703152086714 14354772110498565182 17667750015544779510 6615897293134837516 8453078152252328039 16182123636022631288 16399224423396813048 6907190652367836350 8125291620751850762 13536962977389750563 4474474960177315149 3350315724043729295 2494582986661637131 17795375591912746639 3317609838205057103 3332932661929536456 5718659051111027360 3131390463519989743 16640201389361593765 15437522129102053924 10017893295189388539 10339130342002971093 6610728572390236065 11570188497552263309 16650159709824249417 6831819065720289647 2742666216072027334 13390120895191265958 4995920988533509498 15635248762071564440 13466380388995489614 549657983576809815 14179999408515490640 17579445858135474039 6718620493357981515 18135945372693930330 13441644382403293939 14938217034980727561 6791307234899044965 17214702358749182481 13803712096810894430 10386576549725385074 138765215641419719 3620288061821643909 7674686533329105942 15346667725145888598 5441906116658803573 10494949243715727134 3862099706760533610 16855479731893444719 14144446914882156620 4358291233218155510 12726049293401640861 3273188957151720335 5466385232734312294 8267149074436658065 17663089540546669663 7431502780264991178 6467025419160499983 17481887102329378536 17194888242259750592 14960927816746146146 12826028525711985838 10665782137250858276 15032308901025568326 2123732288087854351 11871865340976010046 3425047310168774377 10648004584384760390 16098079244668801548 760008663896059075 752660979000789931 3453327258891683083 11940847774347384735 8355270132542321555 7309472985370064627 15175977378087457095 12334715042229757466 3199827375781516602 8240476713837569529 1374448360833555508 5614223625533200796 13530356266045181473 3822661561319257971 14747156886984498576 1306435035910358720 17640898975242526909 470042208734383426 751945839357538273 664501564327681439 273346061742431570 14846133511109273384 13750859219832035617 14468712902330573965 10824725713234675832 4287935550916568147 8747454165089048157 12376971623583598458 1905025525064365138 15778409900574221191 15719772119172922904 17198444312100278730 5475151460252136759 12463760976277771097 16219607982176192929 7034630924681362141 9403965535020516150 17630247880204828416 8512386939441733862 841048643983709398 4966330557557759088 5939745152374685092 1446678231077392395 1488422892558633666 2057048885631540280 4739198976378135443 427853449843834228 13010193941859400826 14293112023508565215 16939648339725770603 9366872782890167787 12931988323579975267 2525379721104705137 4146687608377090300 10700038328131242572 13795615445711370252 15194012705516862870 18372399400319900053 15772505307146706459 9988662582932776925 17099971029212471077 5853120819206431849 9936250310266089790 11240293184116786202 4052100786780571146 6931696328116574457 1605967517751261417 17844823522861758376 16083121988773429899 14651009520593971574 1678683458506045557 7438023138673661818 9462420645682085827 12022126911916600869 8449495600780660213 9212042644486957154 17006763263155126217 15839218945911968221 7564032252060452102 7989893104172871356 7835132856899905864 12293631209053927735 10819025950870034178 9882842187038097889 9435862900248192162 3249757711527388918 12306040861217494520 1377621027994982860 13369516500304956405 16732266035409002274 4455858688577140731 2409982130839962977 16603778139610000317 855729565581951617 3019606955774182410 12785791014700069772 12084229443098136622 15305770913060689392 6936596009594109719 5737876049506936117 11740910617963605135 142035634231035246 2139461334766970499 12955735214662580331 7863254352211107540 3288951337998514750 1223545751217403452 1097829734447133826 9109393487940105861 1391879626645089657 33148531667149585 792825293428730520 7520130352574122103 11157937447674334698 12984996426848015316 9616197921475720007 12829666548750047869 13068476524998001846 3310522013160220807 17404949969835180390 16873232865057699154 3075788322158526295 1423335251072271211 7676081926607770273 14433478742265536645 17963431465771080004 11038110565624805474 17239886611334131042 3261879410583000733 17856493672427826322 12265691716570664638 4311426639124019811 3326740971984126084 9753123364184576712 10223704706069490981 13347908319244302806 16584586480442711683 12427333958055669311 16941476846751903930 10776364896997450248 12234527853206961829 13733789269816004707 6510638629474394078 6873414238695565452 1049063106848720572 5716474882171263466 17825540713935706128 9169656129391423603 10644789161925661360 7151505622019915211 336709969491160751 18390395246546919893 6064701157253179739 1920081003173232313 2244285921884036089 4234554734718929099 14211986651762569048 14385237979785177998 4075514761501256214 11745443453386574880 2601458207350425971 5943798137281352674 15833714082068820148 15083606657035379758 16903179979269580167 10941608523155377667 12452260782386851811 3600490677957926209 1997090910913740376 6682204644702875448 2703110194617726305 8882032707103239136 9829096503259261481 6076830917009623453 9596733288539932140 7803034633298535724 14187085554818518130 10395801138557894943 11085161177077567522 2120452175443106181 14564826489778905785 7686744825622877506 17054109184076279639 2622367404482630921 5578038878394488675 16270373405737134036 8786472083989901716 15119860902614349798 5256275758955409654 4361156108752638332 252438491310402912 113
next_genome_id: 10100
next_species_id: 160
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 11, 24], [9, 5, 21], [10, 6, 23], [11, 6, 25], [12, 8, 27], [13, 7, 29]]
  splits: [[0, 6, 10], [0, 7, 13], [2, 8, 12], [4, 5, 9], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30139526623669904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.793426877092331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28709893927077057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.258252581575069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8184413561196986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9780249073247331, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5082766465374735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6503300415194266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15332146046201856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7296080036203578, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.550341016449839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4514641356604681, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4243894387648974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.951380045546264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33386833092779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4811509662823117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0225861511584301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7981353145707886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49651799451700657, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2877103527143534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.639213859955856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18661864820250418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6606417053134888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5421897127015987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06075206175538472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.825731538376673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34261223713880284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45874940502476447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29875104534493047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5260065752394998, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48574556467353447, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5091713715019065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32012739017870767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3502726167462732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9889069179505641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20500853282747894, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6068284522241436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3666167404868043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0964258806126768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4349117452422149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35715207771171936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17837072333429993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008458059285054276, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13339957664760596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0013669701602089523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0328344509597467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9620013749047551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6140252795304556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7622576236279897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7910319811198632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29634972402607995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29440161365519324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.51173497967773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.946703861387872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16516822741006232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0984303764215717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9239698876719042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.235718594944976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7243837301195987, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19041184142586998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3123078364151328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38603146271628885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3124515407196866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5990849408349228, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9130304904960361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7082308435677287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7056010039058462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1858766298127827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0315155200167754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10011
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1671971106592163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4172112324105959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0865076954485935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.015456083494077599, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20269480979687204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2824691648765825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9375610463424948, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7920751236882317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11478815616375282, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3560655867662291, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.208712280011545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.871621639720308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32097510139248203, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6702803528328866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4128069806671799, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8721931829613279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5819889207099088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.030407729419146712, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2884081125260436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2625949680177099, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6348513277547585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23442737813738856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8682565728794889, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1592326953406316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23834221745511397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36839631773503834, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10820115752877058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.091156361799125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6612747456938433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3529347100879408, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32513867533073637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21164991904008779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7692373987022296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3845438031211132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21341732075512881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5670247804619835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4107627919498796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.374929353785401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5588051226430104, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3012857920849736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2638353409539515, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6588406510792708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0950790227452403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34234965376161286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09069152808529217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1019310133637918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12226600553089784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6769216805116745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.167356960111836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43954666310795193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1093658616407944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1401885170880304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9694103363836616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8971976874489487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1932370162239683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5331819377107916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2073770854694521, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3477424045164155, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9236307798201993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6569239129793978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0311781912118767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6255110422384551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4846791587414712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8445351092361193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9047808016768722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25303277286515063, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.111166157587166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7410390445332766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3238418875968145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5794142078169231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2958292701089942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4524982862615946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7109409380351124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.023672563770580468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2152103819181255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24273053807458325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3250963488830483, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.053505001810419284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25311803038131575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8737006623376142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08567569330871067, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46351351807108887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3403736800101673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574167012891072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02340476913618042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.142972854236977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2071648221783981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05006005859301693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1959901160822163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1301248660251297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1316810495196044, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.735011143381977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9484509988214568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3739139763978543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40602464603405347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9714992261330178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9239732477086027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.630652322410845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5182282212180225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.117706858572777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36283419834377584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9508976810044283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7036191284599538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.183114602062322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5057941970206654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.286572546258103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4167145181880367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.486587435079856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5301325960588973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6307272561649766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6598464348762314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7052196842202387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.605796349669423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8315363580707391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.253143709125437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9471886089799528, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1012563682197705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5626719012695303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18012889812282096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.678997044711052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2721411263177647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7654510094821485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.815681084515649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.234154268763326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.099077407493841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115160259192731, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.015518475081402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2863991718223084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.62789617743172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.11649076318913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7966296097461902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.793458402280216, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9714992261330178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9239732477086027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6348713459973133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5182282212180225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6410952665941463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.117706858572777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.284949159332923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0059356036574862, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3840655664851187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.984021544367266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5626719012695303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.183114602062322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.50612524022885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.286572546258103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7654510094821485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.88880767948001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.234154268763326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.7786663805848035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3281460761102537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1661594444578642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2863991718223084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5263237891343318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5261704599102037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5865029442604954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5337084477168355, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9090751921209477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2721411263177647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8204951621504395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.038854023889991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2483302619887109, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6457585539829402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.108013662446325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3882112337529566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5117330134589937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.793458402280216, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.164574361619109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4919120391937706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5626719012695303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18012889812282096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.09955341673543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7654510094821485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.349838087103906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.798039873992235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.5184704321049054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6511336505522533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4139351364701247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4077894449404713, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2863991718223084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.62789617743172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7973580558710496, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4517778076488106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1551930957874097, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.124881420174012, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.984021544367266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.183114602062322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5826008371541285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5449856583206074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.501981301106294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.486587435079856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6307272561649766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9173471409189866, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.605796349669423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.933481108858785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1973342093377126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.793458402280216, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.164574361619109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5626719012695303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18012889812282096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6694522363341346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9253621289653886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7654510094821485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.815681084515649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5974397125600808, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.7786663805848035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40904539658177147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4139351364701247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1661594444578642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2863991718223084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2740012232750558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.11649076318913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7147507118226943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.420794263566708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5695150066578503, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.984021544367266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5626719012695303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18012889812282096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5826008371541285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.286572546258103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.815681084515649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.507848971596151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5892934865394763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9103843235427441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.62789617743172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.799238281500047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8315363580707391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5406169070209272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.793458402280216, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.984021544367266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05222001263441245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5182282212180225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.117706858572777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8316761182332275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.247991049513473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5117330134589937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.793458402280216, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1700238917251067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.630652322410845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.003198320071522487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.381126581096825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5182282212180225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2721411263177647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8204951621504395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.767207355396048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4303379229041856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6457585539829402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6957983987525824, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.984021544367266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2721411263177647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.608743398596759, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.272618006917375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6962774380199999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.879629984262995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.108013662446325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5117330134589937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1718157452895217, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9424430560204864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1181404874523329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.425541975375166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2721411263177647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7654510094821485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.302498940946251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.464053724075152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.7786663805848035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115160259192731, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.015518475081402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2863991718223084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429640760049979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.11649076318913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8315363580707391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7966296097461902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.793458402280216, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6322781789054877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02661224752125879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.406442957215389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3386905508568876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8204951621504395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.486587435079856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.26766057073279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7763164063808177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.015518475081402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9103843235427441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.605796349669423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7409837205235617, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5077144558157483, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.164574361619109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5626719012695303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18012889812282096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.051143530660424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7654510094821485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.815681084515649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.234154268763326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.598241875890055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7273365709929824, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4139351364701247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0855611516376116, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8197460656453166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.62789617743172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4025106113320158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8315363580707391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7966296097461902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0392410351353547, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.043841691243169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0200934258372223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.177881345077052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5182282212180225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.117706858572777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3215132507421534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.25444341441399, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36283419834377584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1505198839712736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.299915996657743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4600090661440273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9464338146694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9675795690735887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2721411263177647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1654786837853564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.038854023889991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6733143770226029, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1361836843390747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0732718257438128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6457585539829402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36283419834377584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3260704553784886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6053015230818724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.116923405434584, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.549490332521703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0149953722699134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4822960473759428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.183114602062322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.144879438835711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3381946906896993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.286572546258103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.371629463063835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519323331336122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.44509659867799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6307272561649766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2145717660172095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8807387319569936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17893238223197522, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.605796349669423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8315363580707391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0602947332784711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4555021660290883, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7533740669281785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8025249266220744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9318407384012156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9711417692135407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7305199039918533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.834701091749876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36118671670981367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.513409322323119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5770861846645323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.472272046647447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4715568991313743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.132979637156426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.528524447519373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7052549210119661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2877118559791514, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.338403790840632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.472272046647447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0985939618151612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0502290572480268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49330808861647246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6574560930175105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2877118559791514, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5151270196249051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7177985080215583, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.33258706300356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.028609808982659468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.535671474718802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2958968502799807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.264059301140366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33340469903880465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3505499837626531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8029035338507003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2250654254176898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10049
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1090179677982555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.357498226397709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.19900108411015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8807057006771113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0691400876672958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41708151783607006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2353635706241883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9592936734043587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3222312142852752, enabled: true}
  - id: 10050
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06019816437211789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8241547170491426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3630936074866828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8807057006771113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7305199039918533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6292235488476534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0997280294240685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2353635706241883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.026275975425742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3222312142852752, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7533740669281785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3260132954178396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0647240573770456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9318407384012156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9711417692135407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7305199039918533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.189170610094388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.489297941572707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47521812132580044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23235866540815875, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9333928634866673, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36118671670981367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.513409322323119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.553980963762107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9810562297067762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7305199039918533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.420545972073806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.834701091749876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.968252292155733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19680626804986256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.314378794558877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5246618303260366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1328888238454216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.266468180069021, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39195182346411245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.472272046647447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5104495068296124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0502290572480268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.528524447519373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39765441285732317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6284825725847916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5850496350202223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3532368240551556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10054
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08890596010306395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5856125892930141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.284329159586567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.968252292155733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33340469903880465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36027978943870653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3407862669587303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0852161129979434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5251850339822028, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7533740669281785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8025249266220744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9318407384012156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8673618982570683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9711417692135407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7305199039918533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.805138552928409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.871356502648859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1719337863310222, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07835849542245832, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36118671670981367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.513409322323119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41906523476366786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4235701657047882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.476793140713572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6379948430076423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2092437542155438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.829619046154808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.1646965870883825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0311447706257917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33755808011543836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5289286364255594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31063128698278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0008124097503366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7210583997923345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.044893027211687364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.1646965870883825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011027707811618548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7026555285982314, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7233192658241148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3794229122009256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4060689599605054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2250654254176898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.59905013410664, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31063128698278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2167586574182407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7722293557176334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7739092841183173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2273210110547996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.528524447519373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.753790557814829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3868531391660771, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8029035338507003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.611264425831446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2250654254176898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10059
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3964156529854037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0241338604418628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3630936074866828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8807057006771113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.4006893817714925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12539533399070085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24799759109069497, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2453262228246387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9592936734043587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.513930059671051, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9443468066855953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.934111765710369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40855536359915007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07079676798283968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1923286075328523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7554674377050297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6385022876942259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3868531391660771, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8029035338507003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.069639789288667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1346512935069648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.57027857699772, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19708391206990833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.438566327957525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0130785562335127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.148890580441704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5077834137266293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.23072598571695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.52313552838496, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8702162532651165, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8650116678438495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.001861083024636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09634127280437454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5041609012311798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.577746524293045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4386236664353436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8029035338507003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9592936734043587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1547086490888376, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.908003184888133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.476793140713572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3794828802326204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.580545617379779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7408063733528543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33755808011543836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.896732907241671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0773256052389155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.420545972073806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.162264346779683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.74226374687174, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6323726854259015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9411590622028227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4661158340796046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08882759703918741, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0773256052389155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3532530176906745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.536662394256675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8844527120749786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.0587178458119615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9411590622028227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2930838961412707, enabled: true}
  - id: 10066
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4210174113925214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8928949245489226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9887422772222461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8807057006771113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5017185807221183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0487352590654804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.524276171950925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.179750473713613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3861969211304404, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2353635706241883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9592936734043587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3222312142852752, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.468723129156143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36117552576450435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2823709956319305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3630936074866828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.408085296044579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.004440053693719026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.644766165032237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06561029542104321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6152271516127907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8595214464875819, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.876671634577808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3222312142852752, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4474112501184662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3630936074866828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.334161271907493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2958968502799807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6368410641041846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27864673039369614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6872658001473197, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8456865097460482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2250654254176898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.512466009313273, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31063128698278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2597014054388067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.535671474718802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2958968502799807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.444648880289031, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3028477794097636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9303000673394359, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33122347615389136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2250654254176898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25380513453570586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.99988172246895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9943211766356108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2564208253812419, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6890798281728547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.059461225795219286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1606135463189045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2206237250030307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7533740669281785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8025249266220744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3694779592089719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9318407384012156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3161057078376939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8807057006771113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.190759735448285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9846927384434285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2631510562281175, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9240963154286448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4152637916192066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8160988531575695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4532261907252826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9592936734043587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3222312142852752, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9880173214702924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.717554135336172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9739337025316137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3904085009900724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.286937609437766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2722342482673659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.717554135336172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1469459995181222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08267790251057061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7585122733874097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34503398969532456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9997740297585207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.574570090097581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05497809361141873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7874296663929514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0482880902134177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.717554135336172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9049590052219214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.396656363608184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6492003399151023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10075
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8504873137753313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2517137099334041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.717554135336172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6709672785748464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.446351157068735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.81467247214784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5775400858675648, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.717554135336172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.657803266256638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.019793497581966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.151001514332371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.717554135336172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3153566402748844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.525343493663142, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.110806011837794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8694292065756588, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0178267770592084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.224230927789123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.125077733552425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1115240610324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.265623954357261, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7626435076597429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5970298521667576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6831948998547386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9400091766050522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.558115972702587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.545337538398781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.411656097143334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.481227222260882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17572013518519514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.683509876035104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6112633761525753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9932086321561784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.537190035356849, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0252306688047605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.717554135336172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32302945440372466, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.256853448083948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9724308529334287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0030150501898383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.601958027050187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.688311247970253, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9690832325833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5423970718560593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3848331781153673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5139248460616779, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4809753436136869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7133324572973023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5190680464801738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.045200721122849, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0756335233516252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4108532564135055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.199495471760041, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4718797622371884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.717554135336172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4465798575171642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.325663669087911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.028548762370407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6160779752851758, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.014619905512769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 10085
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427740926005378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5542818570687025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8367524083332625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7683940842201418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.827515670078223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6058628756122648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.903943298443904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3154316565591821, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9808398231820483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5636652577645784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.428154368153847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.9907116375218505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1693080975710768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8287549390727513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5821243289623728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5122953182673112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.733147619660587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15144559397266288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6067469073430303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18180316463540744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8809116514632853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.005264549111366756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7878935313338806, enabled: true}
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
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9808398231820483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4111691895735652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.35344639561401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8579201894446666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.285442428454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9119240513201629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.407640391232384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.342318027691182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5428944835428224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18180316463540744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.771376342132228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7147170344385718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.508190520330839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2000897904343657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3477307297223927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2785944433942543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0955631540944362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.866943066575494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5726773615192189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057082112075547586, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7105622426509792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6797581334388572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05701729897247115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06284181662584665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5435798305616371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2024296132616616, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.454820991722796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.109708064369417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5511484625308752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2535504388993218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6791790466914867, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5904139289896004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0478183179747265, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9964354739231378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5803491515283893, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2634026163930994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2703377313850364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5662755235925827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6952607671692363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2584925931224492, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.456421375921763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3706199349769417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057082112075547586, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.508190520330839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9708317257744354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2785944433942543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36938784662157165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.671383456588264, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7060219448422342, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.508190520330839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2785944433942543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.014588540032428508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057082112075547586, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.508190520330839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.015462558181121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14449582603060634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7874749107458574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42191739264523515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7899917458594373, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.508190520330839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.417416564992241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9664172839780001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.811732968785944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9076296381293573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057082112075547586, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6555371704638384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1151766312195557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2785944433942543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5879616949514153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.104201856910452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6969454490031385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4908686770873114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3088209406472108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.063038955763825, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057082112075547586, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.508190520330839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9947171940402244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.652852364527658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2785944433942543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9576327677659691, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.307776737681176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.073018850542467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057082112075547586, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.508190520330839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.047951543621966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6791420449549515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2785944433942543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5430076438907676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0328429955766114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.555159326319379, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6095495416286703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057082112075547586, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4483158449025546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8621217705513723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6740135954829615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.149562208421063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3921900491701069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.055781677020036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189486613760584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0479960964530641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49362544131089514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9995069830562664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057082112075547586, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 30
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025]
    representative:
      id: 9902
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1766739224737712, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.48774085168389525, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6452585161761956, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
  - id: 131
    best_fitness: 10
    last_improved: 87
    created: 87
    members: [10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10041, 10042, 10044, 10045, 10048, 10051, 10062, 10069, 10070, 10076, 10078]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.7310552945424824, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3946698597008875, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.1927336975137948, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.10378172989328927, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.325241734505572, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.11897688998626, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4076338701122695, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.8749312003484837, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.815681084515649, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.234154268763326, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.4023155039406703, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6396438913920632, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4139351364701247, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7266777825719106, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7351546622215057, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5195621408614847, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.11649076318913, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.6317845197956795, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7966296097461902, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9028627397303821, enabled: true}
  - id: 141
    best_fitness: 10
    last_improved: 99
    created: 90
    members: [10040, 10043, 10046, 10047, 10049, 10050, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10063, 10064, 10065, 10066, 10067, 10068, 10071, 10072, 10074, 10075, 10080, 10081, 10084, 10085]
    representative:
      id: 9952
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7855483315400689, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.472272046647447, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.5406023939172275, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0502290572480268, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8207032209715306, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4510487438036765, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.164968232592581, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9107031912260544, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.09880166512165597, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6574560930175105, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8355238225133745, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.2877118559791514, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1606245983234702, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7177985080215583, enabled: true}
  - id: 154
    best_fitness: 10
    last_improved: 98
    created: 97
    members: [10073, 10077, 10079, 10082, 10083]
    representative:
      id: 9928
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.975170211458345, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6441112360148802, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2870946446160307, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7268514181575454, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.717554135336172, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2158151160714135, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6674252077332308, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.2179023094330654, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.8401056362261383, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2593081110145019, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.572436013773587, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.079177488430141, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6366579409178181, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8825233646363628, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.14917780227968785, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.362459229751846, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.476391112228289, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3616894455157476, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8393529703718072, enabled: true}
  - id: 157
    best_fitness: 4.268847754774967
    last_improved: 99
    created: 98
    members: [10086, 10087]
    representative:
      id: 9995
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
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.327659111481018, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1168104631061195, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.48811819343522167, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0054865840733407, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.226415618060296, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8185252500496987, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4238776513423819, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6709573779079776, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.5996903073259867, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.7716285346876335, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6130409253618274, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1713712217843881, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3398231263933842, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6345581618140601, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4656019034569432, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.676968257106287, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6379674134251572, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4513624342994196, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8642094409048118, enabled: true}
  - id: 159
    best_fitness: 3.6334940612252127
    last_improved: 99
    created: 99
    members: [10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9939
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
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9558633080631225, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4262600618844052, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2087632475992185, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.62292760757619, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.491355568857749, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2785944433942543, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.46203202713373503, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.835757586418833, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.880252628989044, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.974411803857501, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5088486425410917, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9947609052203604, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.023826770861582247, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6580614560172697, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6434336216555566, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.9395195611099036, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.17048214669854533, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.0234365202242413, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.11260605441956348, enabled: true}
champion:
  fitness: 10
  generation: 30
  genome:
    id: 3020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
history:
  - [0, 0.6056562956385017, 0.008317207713088675, 0.062079683612386444, 0, 17, 3, 6, 20, 0]
  - [1, 1.0698121284582507, 0.03723547756149719, 0.1720618909871151, 0, 117, 5, 6, 20, 0]
  - [2, 1.0698121284582507, 0.02774247333070777, 0.1439896353338974, 0, 200, 5, 6, 20, 0]
  - [3, 1.879016230625392, 0.04540845020692662, 0.23330252227732212, 0, 366, 3, 6, 20, 0]
  - [4, 2.91630703513041, 0.09000310547579388, 0.4130454192760674, 0, 421, 3, 6, 20, 0]
  - [5, 2.91630703513041, 0.03863016475507559, 0.29520013020425245, 0, 500, 7, 6, 20, 0]
  - [6, 2.91630703513041, 0.05669740160542459, 0.3322108014429376, 0, 600, 10, 6, 20, 0]
  - [7, 4.5375218334604615, 0.27538485031373944, 0.8829207753821269, 0, 720, 5, 6, 20, 0]
  - [8, 9.528906098752225, 0.383335809608146, 1.2999185410389082, 0, 858, 6, 6, 20, 0]
  - [9, 9.595291117395108, 0.6611328942127751, 1.7474401652269589, 0, 950, 3, 6, 20, 0]
  - [10, 9.595291117395108, 0.36185351638298846, 1.2001587167650323, 0, 1023, 3, 6, 20, 0]
  - [11, 9.595291117395108, 0.48662659747087106, 1.5332495689692227, 0, 1100, 5, 6, 20, 0]
  - [12, 9.595291117395108, 0.42474629626323074, 1.4026230541972395, 0, 1269, 4, 6, 20, 0]
  - [13, 9.595291117395108, 0.6644633636391656, 1.766011993867471, 0, 1300, 5, 6, 20, 0]
  - [14, 9.595291117395108, 0.33762830014506134, 1.4142273410567006, 0, 1400, 9, 6, 20, 0]
  - [15, 8.859523739362588, 0.7980987366016368, 1.950097448106015, 0, 1502, 4, 6, 20, 0]
  - [16, 8.859523739362588, 0.7422564108541378, 1.8724369572653599, 0, 1636, 3, 6, 20, 0]
  - [17, 8.859523739362588, 0.7702316722779575, 1.854796805708205, 0, 1722, 4, 6, 20, 0]
  - [18, 9.075010956939273, 1.1119891344057518, 2.369978873990369, 0, 1876, 6, 6, 20, 0]
  - [19, 9.075010956939273, 0.8630499780568839, 2.1931837366375064, 0, 1939, 5, 6, 20, 0]
  - [20, 9.075010956939273, 0.681571722433209, 1.7756639362469215, 0, 2039, 5, 6, 20, 0]
  - [21, 9.075010956939273, 0.9456258774841959, 1.9756929671239436, 0, 2125, 6, 6, 20, 0]
  - [22, 9.2477107170793, 0.7786187928524282, 2.019635906950719, 0, 2211, 6, 6, 20, 0]
  - [23, 9.2477107170793, 0.4946685144348516, 1.6956892770639236, 0, 2300, 7, 6, 20, 0]
  - [24, 9.2477107170793, 0.5946441945511451, 1.874303275111971, 0, 2400, 5, 6, 20, 0]
  - [25, 9.2477107170793, 0.46681704039118493, 1.6831168336039444, 0, 2500, 8, 6, 20, 0]
  - [26, 9.2477107170793, 0.9281307155321246, 2.090225814328515, 0, 2600, 5, 6, 20.01, 0.01]
  - [27, 9.2477107170793, 0.6062141993857775, 1.73897674948627, 0, 2700, 6, 6, 20, 0]
  - [28, 9.2477107170793, 0.6841678466133035, 1.8119647574239226, 0, 2800, 4, 6, 20, 0]
  - [29, 9.2477107170793, 0.889265321585481, 2.143787177701161, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 0.7286423695630845, 1.9490770054836957, 0, 3020, 6, 6, 20, 0]
  - [31, 10, 0.839704198625455, 1.874790178420208, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 0.8231674326047415, 1.8502825177130227, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 0.8674459796919384, 2.1354040025798815, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 1.0835411766779022, 2.0702034095056048, 0, 3434, 5, 6, 20, 0]
  - [35, 10, 1.0181101124871927, 2.1207981896309103, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 0.7003909992480559, 1.8494846606074982, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 0.6127572752916924, 1.6525806554666111, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 1.001487042842352, 2.2558439865606412, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 0.70431973920778, 2.0959448350585053, 0, 3900, 9, 6, 20, 0]
  - [40, 10, 0.924033830789146, 2.3043997783464505, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 0.835589332338342, 2.1392363212755052, 0, 4100, 6, 6, 20, 0]
  - [42, 10, 1.0878903058730887, 2.5036520964932714, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 1.0829534896021378, 2.4301498879471013, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 0.7794145323169398, 1.961675399039595, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 1.096617763177059, 2.3717110414024125, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 1.4016281714635284, 2.512981839218721, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 1.428807891636302, 2.755092755646612, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.6872964180934666, 2.9559395120557506, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 1.1790605799603642, 2.5231978421598766, 0, 4900, 6, 6, 20.01, 0.01]
  - [50, 10, 1.2751216172587179, 2.3769996168075123, 0, 5000, 5, 6, 20, 0]
  - [51, 10, 1.1413168197725383, 2.369833488430827, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 1.405422664203038, 2.577553112164435, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 0.9303969975058998, 2.072329798748585, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 1.4584521996151465, 2.472324203567504, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 1.2663910184494385, 2.700608087239758, 0, 5500, 11, 6, 20, 0]
  - [56, 10, 1.5442670569893557, 3.1070096131524894, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 1.4330166390115628, 3.016980707204446, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 1.4862774769573226, 3.038076967157833, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 1.6082962668592058, 2.91741537388194, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 1.338123902314764, 2.7288339210410437, 0, 6000, 6, 6, 20, 0]
  - [61, 10, 0.9969214040041254, 2.3371214686594266, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 1.197580762098064, 2.650357856645608, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 1.0455650729533306, 2.2664757579919534, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 1.4283653599991208, 2.6238534777745404, 0, 6400, 7, 6, 20, 0]
  - [65, 10, 1.4438653653397222, 2.90233921513384, 0, 6500, 7, 6, 20.01, 0.01]
  - [66, 10, 1.6534691255883354, 2.94801545406109, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.3529928344541438, 2.765083127357478, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 0.9698389285405591, 2.516981422382894, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 0.9299650257467775, 2.4935116849931567, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 1.3765670713058509, 2.8168669365932044, 0, 7000, 8, 6, 20, 0]
  - [71, 10, 1.1636314383729025, 2.325664340049809, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 1.3739390428830505, 2.7419660751044703, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.5427498005045812, 3.077157096379984, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.1491951625014236, 2.6398234904633227, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 1.220897159351248, 2.43976005388609, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 1.4445628810108095, 2.8045043103491527, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 1.172606624016069, 2.5679315975933963, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 1.1190082009817741, 2.2322942199239977, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 1.1119521320505341, 2.302135698374595, 0, 7900, 4, 6, 20, 0]
  - [80, 10, 1.3412251827702932, 2.628463104421217, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.3938520640880663, 2.4951528506855487, 0, 8100, 10, 6, 20.01, 0.01]
  - [82, 10, 0.7581281409714474, 2.229035573600019, 0, 8200, 7, 6, 20, 0]
  - [83, 10, 1.0880506548170776, 2.4211093447042584, 0, 8300, 4, 6, 20, 0]
  - [84, 10, 1.4867590475468397, 2.910569186058628, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 0.9740469423070411, 2.299028152855629, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 1.0319289670611886, 2.359925091493843, 0, 8600, 5, 6, 20, 0]
  - [87, 10, 1.3794166020491938, 2.5995263164951146, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 1.2137494963835567, 2.6354860984233, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 0.8650854097312677, 2.2810002503819335, 0, 8900, 11, 6, 20, 0]
  - [90, 10, 2.1272034431066893, 3.1894394904892045, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.5075769180771923, 3.065415098882972, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 1.5693092810606735, 3.0033510938835777, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 1.7660644413261082, 3.2979075206044817, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 1.8445385135390517, 3.163855933811698, 0, 9400, 9, 6, 20, 0]
  - [95, 10, 1.3297274262360452, 2.797132822464253, 0, 9500, 7, 6, 20.01, 0.01]
  - [96, 10, 1.5451472458783864, 2.962407103271767, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 1.2063433321154167, 2.7059857219316186, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 1.7238353257660333, 2.8148097353384154, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 1.7367786479690688, 3.018921984037135, 0, 9900, 8, 6, 20, 0]
# checksum fnv1a64 8367a11f997a7b87
