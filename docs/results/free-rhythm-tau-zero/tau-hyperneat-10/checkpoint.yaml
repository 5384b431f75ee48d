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

rng: 6921419547825946057 2718221725168294545 11131475335428520307 15765286865197438861 3779208513787703591 15840747708094474606 8502120108483618866 14903100544659533668 5798095592538582348 3543564815626197841 12134227030511414024 5611910832182531758 11807527094640012540 6678406218115778425 16907984349195611465 2342444476682294200 8161178624101124043 13380168355912818935 11988615877048502964 4421700457411985664 1062219638621150770 9825157343858737313 13225920640813823498 12914383199070918952 16437294174043256579 15335888294879479525 13831896261818608278 2302186204890222311 16544690617726759870 11399807403678235255 10589662025364600474 10588403737963987678 10805641340428031976 5878197231459830960 10024325561272870156 776060580112483628 8828749960003475274 5028046893893516790 10521628236869010989 10729332966041961403 5159635576427077841 6048276175312949381 12751849075637301849 17506212359708494960 15782576504403268548 8207183849952475309 15882400337013619990 13866254135458609944 5119802405645565647 1151532688495002310 5750561853489133586 11056370542186699104 15938497213641379455 10467984895960576060 2063302476761270646 8022199820550153757 9143707785974080980 14556648567325474678 2231718900005068609 14771508793253892024 16408118379953867854 9621163840333322192 4212901686007443935 2565671157346090511 4666725514319797836 6602654113707333935 449813061820711755 3432838378687115605 11598323250671244574 6951481052449332540 7707951848457516342 16957382297675980408 9829961146333752597 16331274410572686619 1246426048793437640 1939974586145853370 8626727699931287686 5585178317620717225 8541814093408376959 10926677097969315011 3025882654143329906 7703179487049130019 4525635570247525401 18170458542628246633 2407674648752635740 7058965313235609598 18221543972740985959 780585123486625128 17694736949595815042 6274385983525731196 16952790333449546245 8486086079930054036 10793895461487859847 5647134440494003148 2747987203375040693 8272626894075456578 1548737748915393511 8935168113914243629 759004222734314648 6910660795752762732 2711271243678040863 13734369502680817201 15980361998691934336 17998311079445173950 7793805172563156490 18308975911464611614 31787909499114834 13899396713719646771 909007171862793254 1336426441094671158 6719572331467516844 2792838559374751749 6448632506383615541 6088111492720768953 6076947889941422956 17401663941513473993 6315658869810863865 13955309939882058043 5932605652413334298 16547793945686884648 16892815589362004533 8987783217955717266 10791477750178574501 13475507399293995586 16460844686790389689 3537566712529447863 3064943038231985924 1625553986893776462 16979386316495248377 1717395251518225759 5381274349019332141 7617502560244057461 4802738692495826250 2390098823520828051 7635667669358146393 17374475542995028570 13804385995208238585 17530247833906623007 17515653982758902485 13558987510363632959 17983098558151729790 1152375425366076419 5133846090063821227 16314490119368907690 13579343821507523117 17494546619553827553 10280921503611035560 8060033215397577077 13299148148218559655 7972210516539281947 1928573194814972235 12070427347668231195 13126576831576580805 7273906425031459342 1862012379569156822 17163160355472275452 751901117188526270 1091789141667570606 18129737407346132065 11280805384256621931 17731050657283868728 8704307559014942778 3860039666952719673 7349451935177749671 13817234198962080175 302421997828689862 2541519880056260597 12747699059880632501 9681574482799294181 15500392548348750435 2401275181999512625 1539586105493533606 6056832212267492771 13419695450744701505 16964828417386828660 4669887516573455837 5729902455882126275 3733443720430149709 18145921046285259683 4382759524427541750 4788418696976304109 16598861273973987319 8683213230560804084 15227121307606725128 2109698062826212577 6363193096853185939 9611064236274427063 2011606843267255582 15102071267095885698 12934704539751212451 1289464306949020698 109677443110429194 4376243973708601351 7461960284783063223 2552675268364604758 5931643601473518447 726308194798816262 16659748872190567114 9647941875629027943 6119432031449886580 1375482126505079477 1561492525012218080 627163083624912643 17756115823498175646 13070639651810602485 13800955829867945449 11752763583856362643 6896336525023661454 14050599301343531947 13710163262792479963 11991779702257414651 13728246256302651701 8464955825165427287 1057757856319488116 10665562555216335052 1364276671265137207 8981410265618923180 7825001519698266384 29222122394337497 11725498171068298397 4211240620385971350 3332192602462452285 8685093928225310094 883544375201865548 14003521780417869305 1438121978166900860 11501655768234249847 4883090515354125350 14717471240598955995 1885173552832385233 9044670697970524726 12738862409536570767 9360483266971883813 1910441894291391224 15403737953526490862 3455417605054723913 5829247790976309752 8201921218723664217 13493075580128896401 15929011097578325526 2006031035491689976 3818420011320802572 1087184740007994858 12235740762907025178 7477284985356290744 15099747744087235374 8365128804447680150 8381498209135210079 16606072716628372142 5096802909981195069 12450285066191536593 8667335458364798321 16694976816980494493 79040047850614172 17875076005458310530 9908939852477074053 6078662261734235161 11348578962184745494 8973612958252118599 16279568932292803698 17468532542753125001 2697097982420457372 8656910422572579965 3127151873913730210 10183105373130904205 16389660797971064339 13332899079193225284 3611388673217846026 2322992445646276208 14322779190241000060 4614077623730662051 13562330283009830100 11469513798539691668 1532989412133428354 1963435055549076470 15590069649693143247 15820841399898107349 11611081402706235100 2727786679323994536 9162889011136237515 10607583750442834972 14086309082090947732 17810031246923874813 14616955017909429134 10289668564884923025 15078005886199210904 1975541161548386867 11537722110661802961 14328117822250015352 7843505681281770954 11641838370287309114 14170824862683400648 13563301037998750520 9618229720953563835 7529058584181986991 16304305001970066697 5157416655664079195 14832872024511173240 1420194917174909588 6239565925080516276 5402668724758692051 10329003824650038849 4692193654719351699 15127689564958161166 4714870681458599717 17539320057176619304 16512240826935037895 11683625145157570533 1592854186356621660 2375252371108977844 9582325726151265444 6538927164217487601 265
next_genome_id: 10100
next_species_id: 145
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 13, 28], [9, 5, 21], [10, 7, 23], [11, 8, 25], [12, 5, 27], [13, 7, 29], [14, 7, 31]]
  splits: [[0, 5, 12], [1, 7, 10], [1, 8, 11], [2, 5, 9], [3, 7, 14], [4, 7, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3416850195182253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14855819373490645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.050364609863609244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.316959948692462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21686247065180814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6702527211711329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9676506921916189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12216965928979114, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.946878423738098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.235309035021705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14855819373490645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.050364609863609244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.316959948692462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11927492596188777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21686247065180814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6702527211711329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0421495742085742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3679570174183693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8057526341689778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9676506921916189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8277455019991148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1091265327101116, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3416850195182253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14855819373490645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.050364609863609244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6864635280384301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2449587681141312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6702527211711329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9316808940760984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9676506921916189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4839164759622092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.595321122524549, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12216965928979114, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22987325879359877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7432723154493512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3461120217760756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.316959948692462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.773135787863795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21686247065180814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.752481998866694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24698764606783374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03550298849403968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7449068235080286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9676506921916189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06927375538837122, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12216965928979114, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22987325879359877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.198333694444618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5341057532615343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8292208339228946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11927492596188777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2955379152627211, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.254644312932218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6022429976928594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8906398509693072, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4906572114431236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.088872065406054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5341057532615343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6032078144150252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3710812293038748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2180838628443334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2791161680541236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9752218254314324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22987325879359877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7666248826435553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8894712200962982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.003857370304804708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7677679853474128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.04664541117216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5688740411079196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2180838628443334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8683505401404152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5897357345600496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0599093085492433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2247849281637868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.16071484217033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22987325879359877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36929559406825163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5990046834738763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.773135787863795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2180838628443334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5362612368714966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02281580181727816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4062306555967563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25203486578754125, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38373147798326485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31197208283994954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5198579540204641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.040930319700428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.773135787863795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.657967377527445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5700735201031257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12597085557403764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3810571349145029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8039572607959296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5126586430635003, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0819611804824727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.492802961932575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1785067648735934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05306486472862748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3079664498192571, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2320873463091293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8462150615898836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5882957676497651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3840295642322534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2791161680541236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19303615975976723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.321859487733101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2727384965090641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5514591402248483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.037782037579791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6638105844337128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.717156961714824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0812272316482453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2791161680541236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4611397249018807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.796047149760706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8095714107621879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3926023038085046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8097818567977908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1882932428923136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41803446244823467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4432522600210018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14855819373490645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.050364609863609244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.316959948692462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42808041211691444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5700735201031257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8328566071579457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4550906276686544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.944398347072711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5341057532615343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.981121696284735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5036141424064207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2180838628443334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2791161680541236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21231117334108793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9522651639753719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5356851009295402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.244898755885076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.839790137862639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5341057532615343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.04664541117216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2853114956837657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.308155861440074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8683505401404152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5868276656580897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5344142164883253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6824772077537956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06876208718037458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.088872065406054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29585088909827995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4374545406879988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3377327632620033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2180838628443334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2791161680541236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21231117334108793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9752218254314324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.674625555487754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1882932428923136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22987325879359877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08064315926017952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05306486472862748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2606253588099254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.773135787863795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42808041211691444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5700735201031257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8693396990487732, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08993980049467964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2406071511048333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03506731230737814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4550906276686544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05306486472862748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0447458291999154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42808041211691444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2956263389910925, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.435099963135706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7949623249616125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1299167177581737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1882932428923136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7341760099160165, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22987325879359877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.223781115219795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5064930362514923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5341057532615343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1325450286140357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11927492596188777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.033379537074298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2180838628443334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.254644312932218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.464707769552553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.619737436046759, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5536127744089563, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3672296022603883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14855819373490645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.050364609863609244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11927492596188777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5079038576400134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2180838628443334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5241093671095347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9676506921916189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20374925552282697, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.8857261946065944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12216965928979114, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4550906276686544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24586491864284166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8409684261297984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.717156961714824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2180838628443334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3792194308376222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2694061495573309, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21231117334108793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5897889778190737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5513329802374005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4550906276686544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.088872065406054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10743522918657811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5341057532615343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1564418248436805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2180838628443334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8722203315650557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8594837734003871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3294410293254967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1882932428923136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22987325879359877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4904815999888078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48380644270557377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3461560887946815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9355745540699152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45939779659074687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29762174645749817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39583962807289313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8683505401404152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1076271864107835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02281580181727816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1345116764588202, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5108723719217134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8180742785741164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1814959063455974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4011352792759475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.402322457767266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.976560152965307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3279381337904516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6172185044660707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1404404727406974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.670189145915714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.941611614978217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6850197717352677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4174224584717439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43078799467452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9320061857103901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.012978049070735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.0053511050943085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23083852156221096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05489235560546063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23371207904413582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4502573893326898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9064333108631364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2869263701508142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5482452831177412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.230641823125578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09545250979108394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14455789915348102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.982269732570295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9269500318704151, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02263927101217364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8566237459347645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.044042848381838945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5341057532615343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6431268004798498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29011313942520967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3355568492979528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45862580455466906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49361298550405874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6642858567458575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.595186733611747, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.300211346029143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36273254566656576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02064848811736275, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5108723719217134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5341057532615343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9529529952138265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5896936088362398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3430692615285283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1385727328540236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1404404727406974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0879594254351606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45664206988533745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8566237459347645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23083852156221096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3543783828456966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23371207904413582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.075232844172489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9064333108631364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2502102114055273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9318244603493524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14455789915348102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.982269732570295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6528654694046305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.300211346029143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21033280352150158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16388782639663302, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5108723719217134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8180742785741164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2530128555755486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4011352792759475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0825180632958515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.976560152965307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3279381337904516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6172185044660707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5351346288861571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2818136198017726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6351013649385653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.941611614978217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6850197717352677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12278241826128083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43926361084633725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9320061857103901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7270640645345551, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22987325879359877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7770256648302789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5582206307175871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7904195312762199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4511742163229422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013427420280132996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9573271474633354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5962498335613291, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2791161680541236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3511708974233085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5177610930796089, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6286204528266692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0165230319113285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0416374749888489, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7626448568313646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48740885977068293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5108723719217134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8180742785741164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1814959063455974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.402322457767266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3279381337904516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6821209331247924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1404404727406974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6781344623678502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3630273411214355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6850197717352677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4174224584717439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8566237459347645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5496398631969006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7749362432052574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5535843520037365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.075232844172489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9064333108631364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4341536588350485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.436311039881403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.646589187781479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47228385727592226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7857153753260189, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5943206360019362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.300211346029143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0260442537973677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40430401414201234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21033280352150158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5210272407203047, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.304940923231909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5496398631969006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2918235375827337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1814959063455974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4011352792759475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5214023224094269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.012504164637877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3279381337904516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3938644762350807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46398158700508974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9408308577117024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7010552062651003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6850197717352677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4174224584717439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6606455616086144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9851255965864292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.028376975989212516, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6227254119800658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5341057532615343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9573271474633354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8811792331651098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3687206073911795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3511708974233085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7658372357576948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.483748235327358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4730850012265138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36273254566656576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.062340471252970556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7239933270370971, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8566237459347645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23083852156221096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23371207904413582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.075232844172489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1562127581182313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0079406282670864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5267352743702047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5482452831177412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6523194190614656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14455789915348102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.458113960674319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.300211346029143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.79946040747046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48639671061091294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21033280352150158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08478782804389899, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8566237459347645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8180742785741164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23083852156221096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8650150194356786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23371207904413582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4011352792759475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5544628533720295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9064333108631364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.976560152965307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5913512737752555, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6172185044660707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1404404727406974, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.670189145915714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.941611614978217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2075240423219702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4174224584717439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43078799467452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9320061857103901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22987325879359877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8180742785741164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.791730142252038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1814959063455974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4011352792759475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.402322457767266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19473426126376867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.441924752931582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31609050209705664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4528139891363143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011085793357301213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.026519202444872172, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6850197717352677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14135741599503027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4597868380545493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.028376975989212516, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08715489618089589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5116393852289334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4342098561983205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5373219499739491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07740354393016682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.116556525658648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7728877992517352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4896793663927348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.228311142852897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6039473150254089, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.679150440522768, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1419697541403613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2133420293184458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24779776542982557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08598187637586346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22496688314516924, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18692055976980282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.536485507708842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2675106822147484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5045669193399918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28518016345215413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8559979619371905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46393362942573524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7728877992517352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3157025696826894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.228311142852897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0336138716697979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8592181096914135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.685546134265159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27548858750269134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7352292856133547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5673250500619065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08598187637586346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35547313708904515, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37706651850684547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5116393852289334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8848661230643535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42806491348148096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28518016345215413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05287180206933334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7728877992517352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7769465544156542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.228311142852897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6087671769043979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.628965891297734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27548858750269134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7352292856133547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41038425196103034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08598187637586346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02503486724913187, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37706651850684547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.536485507708842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.558088499280535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11044612579787333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03502881795204538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2716410348899633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3157025696826894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.228311142852897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1167582556305198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1910897317413696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.660785000341571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27548858750269134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7915466219072589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24779776542982557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08598187637586346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20970120801294556, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0012284450259667512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.47573370652667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4342098561983205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5556829867364841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150850835262035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4043735544513125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.116556525658648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2716410348899633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4896793663927348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.228311142852897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1200779558351885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.00429885331898916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.486538430436967, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1419697541403613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2133420293184458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24779776542982557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5415622116144032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8388552041682852, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08715489618089589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3482578756827004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2675106822147484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2908218267345013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1580725954613477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.262190611823605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2716410348899633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48109632914598016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.071385581536987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5783078404188144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.660785000341571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27548858750269134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2133420293184458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6314380713501608, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012905474100714853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02503486724913187, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08715489618089589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5116393852289334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5367216746664623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0767425204428513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07740354393016682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20558955034614634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4896793663927348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.228311142852897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6039473150254089, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.679150440522768, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0090947613842953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2133420293184458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24779776542982557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6176130887661684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14446160046815643, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.027620869916231097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.74080737928146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2675106822147484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16853313632783046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0015221410531207763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3280668162634053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12639881262234984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04461307498055578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48109632914598016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9372248814130257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5806707831339594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.660785000341571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22173121288608094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2133420293184458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24779776542982557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5637357845985209, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02503486724913187, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18692055976980282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5116393852289334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9896743613807704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4768654585493916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28518016345215413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.387886544288424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7728877992517352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9571047260018828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06201130891491627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7921337125292163, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6087671769043979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3659389583038564, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.628965891297734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3502106258178461, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6545067544835477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3447727059195591, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08598187637586346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7246629906371409, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08715489618089589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5116393852289334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2675106822147484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4652459014247351, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.686276660295402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7649631143142772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12639881262234984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48109632914598016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.269972674091026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08246134269206384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6081223968119622, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.660785000341571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.513737355185844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7352292856133547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24779776542982557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08598187637586346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02503486724913187, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9068862717776398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6424520578317674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2675106822147484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5204544731986069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2413186929047881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5620783133762299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9871229754271755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4708690586450431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4477254303196199, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.228311142852897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6039473150254089, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6081223968119622, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.660785000341571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38303929614255217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.822943997071043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9529100901632377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19481886549789162, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02503486724913187, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08715489618089589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5116393852289334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2675106822147484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42806491348148096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03502881795204538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07378960550385072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2716410348899633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48109632914598016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2042785989958324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6039473150254089, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6081223968119622, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.486538430436967, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38303929614255217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2133420293184458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24779776542982557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08598187637586346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4287132742340731, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08715489618089589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3482578756827004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2675106822147484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9418563533910402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31373144282996046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7728877992517352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07213623680667614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9652299293579492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6087671769043979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.486538430436967, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27548858750269134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8179612027330478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24779776542982557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19481886549789162, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02503486724913187, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08715489618089589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5116393852289334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.157464771424792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2405333849226197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07740354393016682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.690453308770669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7728877992517352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6601750187017961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3567538658282694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.228311142852897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6087671769043979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.628965891297734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27548858750269134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6545067544835477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24779776542982557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10746346516196836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22496688314516924, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10829694639282106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.366667560127738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.12371464704192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8590408317115199, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7330034119357256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2042416965122833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2716410348899633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9571047260018828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48109632914598016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.228311142852897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2571023521042682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20322233713655158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2921890910571356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5821856493228532, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27548858750269134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5541469943481774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41038425196103034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35417595172702815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02503486724913187, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.179748666195537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4839871734413639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07528467157021365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1991104122279383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49840020902092363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7505665981414231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.618775130392169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8234769215310007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6980727608579658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6702527211711329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6373100953415265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4496192782302321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5617919930930888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.904854979733838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5951708896180258, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5826654419987527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.306026506870523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4148096092334763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2621234395143649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.63062972616147, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5787373560443541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07528467157021365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14351473449833538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49840020902092363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7505665981414231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.618775130392169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8234769215310007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6980727608579658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4497213143254322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6373100953415265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4496192782302321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9856034361062027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.904854979733838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3012330901052576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1097803836741496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.306026506870523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5067304515692392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.538492162495506, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7755963472839457, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.179748666195537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.928727129207851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07528467157021365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7480031190236771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49840020902092363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.115831311589417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.618775130392169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8234769215310007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6980727608579658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2523773155494107, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6373100953415265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4496192782302321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9856034361062027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.904854979733838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3012330901052576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5826654419987527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.306026506870523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5067304515692392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.63062972616147, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5158789192469873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07528467157021365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10226629016795227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49840020902092363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7505665981414231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.618775130392169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7750320785130349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8175177704190295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3469946465295006, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6373100953415265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4496192782302321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9856034361062027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7940566657257053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3012330901052576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5826654419987527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.306026506870523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0288423657784633, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9470956514574236, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0845975771661263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07528467157021365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4169873664615262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49840020902092363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7505665981414231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.618775130392169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8234769215310007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2068887139305331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31562061662670354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6373100953415265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4496192782302321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6012232090334342, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.904854979733838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3012330901052576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.870759633733622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05083586583054095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5067304515692392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4787887828096616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5055572755941201, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7250390568378373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.751587095496067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4567593907243501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09222233970138094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5459686864837738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.268041394407103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7229517568968733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6761822851965376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525110888406543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3848423169894728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9989705517292318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5311329471705266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.010087067466274552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714155159508602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5134181067166645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.582504407401399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09991160302430768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08506746952477127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3331115469050636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7268608021587013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3838945997000631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637918785909926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0524804218857655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1947364635292925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8051339626617995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.373126723026665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4506023350875825, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8998912327945757, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7250390568378373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5643106617144222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4567593907243501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09222233970138094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0427932733275584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.006904195936121682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6866436776851872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5915201744198744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6761822851965376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525110888406543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3848423169894728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9989705517292318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5311329471705266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9692831310545146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9783950476461833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0416600369129165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41105475108359835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47999060753070977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5459686864837738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1615474312426475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7229517568968733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6761822851965376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8252821381567944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5189722845666894, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1947364635292925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.373126723026665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9252990173039388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.010087067466274552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.751587095496067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4567593907243501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1729311605059123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08506746952477127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8900429027461205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7229517568968733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8942929600018649, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525110888406543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08244454161090531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1947364635292925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9252990173039388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.488702771061035, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.010087067466274552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.751587095496067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0027301168631206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09222233970138094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08506746952477127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.268041394407103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1672818802396718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43485379207360947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3780244567415897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525110888406543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0524804218857655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2602286720383624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.237791669384998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8321193027892173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9252990173039388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7250390568378373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.751587095496067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4567593907243501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4403868809763574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4130108273793165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04494059182135044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.291071559886754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7268608021587013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3838945997000631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637918785909926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3848423169894728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1947364635292925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32389162458662135, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8051339626617995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.373126723026665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9252990173039388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5305197470473985, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.010087067466274552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714155159508602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7794504457856055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.447256896732823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08506746952477127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.291071559886754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7268608021587013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3838945997000631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.151147952271653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39216340761239077, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637918785909926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0524804218857655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1947364635292925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0129062725483253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5259098442457467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.373126723026665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9252990173039388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.97574161851143, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.010087067466274552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714155159508602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.340105044637232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4403868809763574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4089051208246715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.291071559886754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7268608021587013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16413929192118526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637918785909926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0524804218857655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.432136913265371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36913859731853893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8051339626617995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.373126723026665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8377203823779018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7250390568378373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.751587095496067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4567593907243501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20904896494221203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5459686864837738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.268041394407103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.346475656492181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5361597581180211, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6464739592321544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.393627013461651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9989705517292318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5311329471705266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29481508325105993, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7250390568378373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.751587095496067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2737883403898158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09222233970138094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6707245174297605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9594940018520643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7705319984122978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7229517568968733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5096904486997546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525110888406543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2215117873325785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9989705517292318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5311329471705266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7250390568378373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.751587095496067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0416600369129165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4403868809763574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0835648613243483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5459686864837738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6253820208714576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.342601140390135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.70718167084686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.845981066455043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4351800486751543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14551293295024292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6000719935816987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9989705517292318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11579263039510312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7250390568378373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5278323469452384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4567593907243501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7107785647205661, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5459686864837738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.154457550698096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7229517568968733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6761822851965376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525110888406543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3848423169894728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9989705517292318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34422344905050206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5849171757416768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.662130665202132, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5311329471705266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7250390568378373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9510204591702234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4567593907243501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09222233970138094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.054478775962205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5459686864837738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.268041394407103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7229517568968733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5966687138074762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525110888406543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3848423169894728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9989705517292318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5311329471705266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0028485038708439825, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5768885744877915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714155159508602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6103667008282987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09222233970138094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3888589446170538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17584174583936732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08506746952477127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.027462102237873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.023809478108673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6761822851965376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7680778166005895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23365919061207385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9867370976419999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7162129779926643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.738723011710027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.661973295930107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.510021099885997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6455420140138568, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7250390568378373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.751587095496067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4904414105853274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2148134767180975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1077669470227629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4188592734728298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2591630942770615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.268041394407103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7229517568968733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7922525580423672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06837226031039997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525110888406543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6733887984435363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9989705517292318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5124091903422167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03520654917051158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1995692555335142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7406684476027232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4567593907243501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09222233970138094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2611772304854803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5459686864837738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.291071559886754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7268608021587013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3304491858047924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0714950135043342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2900372068322545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5618901532782759, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9989705517292318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7192220917097919, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9252990173039388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.010087067466274552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714155159508602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.110976322785411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4403868809763574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5109124659191862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3368970968125383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.291071559886754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7268608021587013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3838945997000631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5026860466914216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637918785909926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.009069854892830742, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1947364635292925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8051339626617995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.373126723026665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9252990173039388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.010087067466274552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6126018990061531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0416600369129165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4403868809763574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5848009832340989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.869163951147282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7268608021587013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26309038362969084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637918785909926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0524804218857655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2058947413211576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.936641939078946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.189926287360916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.373126723026665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9252990173039388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.010087067466274552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.751587095496067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7083636129392838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4403868809763574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044795191952208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5459686864837738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.291071559886754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7268608021587013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3838945997000631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5525110888406543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0524804218857655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1947364635292925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5609858511805135, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26135949400839853, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14422793351138824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.03378835230911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43242752834639653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8950470617839212, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2880596991422324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6170576688430645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.299935337722822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18572253236906527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0532598768271315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.377968672766256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3638571759940087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.560453764427151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09032240308660808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11115239773361174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18572253236906527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2580859372405335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35736075355921404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.046982834841318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3708330382923143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.939060189479481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7117002361721941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1510967319174836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15543616220774692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.496749567029764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47536062225847175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17892677520941397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3096305393808142, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.544397492079294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.911023402336955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.826162578479125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18572253236906527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8290444140192921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8661762151311014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.311012456053741, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2368225585514931, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19677015243945195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21959765044226068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5554281010771946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.928055486806409, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33395843515481904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.322025644359063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3238795813386628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5109104961857084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3521015019997368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8161053188336442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8911991902539276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5330538554897957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3365619251660166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16652957686548953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4467882310406529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6225453338675213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26175718720716157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.422644463523653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18572253236906527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20176067135108733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5609133296513825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8926213485947337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2307189689354545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9373724962943633, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.8178297086584934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5738837146780043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04351031642961434, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18572253236906527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.965715657123085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7902530844980502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42697929698830445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0921674170287066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18572253236906527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.167011581549272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6999880868683543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2859669311113585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.020198191120892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18572253236906527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.81695087750423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9658901561114925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45250950966872905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5387447584285314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6158629635596609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4992744014175676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.228319035414624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6871139297910802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3297667871991865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41383174531885863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.023470450552047356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2845925004566878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4622172462855895, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18572253236906527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4397194228948766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4944963912010156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47806318509395396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16437212998858314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39567433425739795, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3927077753044646, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31867812139499174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8521229392177934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8612734958183261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.50456915091611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.104904023433103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3208055913851429, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18572253236906527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7824768509695312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2712685190456603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16186133602535413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28733249655868387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9499135345887347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35787477100845944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.367872913630356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12554223997030964, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4895277658092068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7339234818356972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2682244795489236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9809691548951587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5487264695630842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15801376685823498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24455398780679954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.543551990347818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5315946324908496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23731135480580873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.73059861874603, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3817514399790689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3766308279665815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1728557617061527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42625317853846173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7729306729808445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.720961233461112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1440171470497454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21951380187175695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9108228587714348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8006905715302284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22486208156325146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7035582578088446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5133597723375758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.073621735441008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20742501588858886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3817514399790689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5166175817163534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1728557617061527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42625317853846173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7338618180447636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.449852117471338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1440171470497454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21951380187175695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9108228587714348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8006905715302284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22486208156325146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9795957243721558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.28538080665898663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5133597723375758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.073621735441008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20742501588858886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38647301124619104, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3817514399790689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2163974349395548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8259445753448806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42625317853846173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.316959948692462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4286000300372828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0037273252832486503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1703224306576644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1260158474909523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6832140078115064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38869368286074724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.332667742924884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5111308786093558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.073621735441008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8010360483705963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12216965928979114, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3817514399790689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2163974349395548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4890719692422647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42625317853846173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6558595148926263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6476026155885988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14560017013518403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3145841102641041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3872178159817407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38869368286074724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04782809881442163, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5111308786093558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.073621735441008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8010360483705963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12216965928979114, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15524233789879444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3817514399790689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3766308279665815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1728557617061527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42625317853846173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7729306729808445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.720961233461112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1440171470497454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21951380187175695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9108228587714348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8006905715302284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22486208156325146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8788321081054769, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5133597723375758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.7267610055055975, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20742501588858886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28766278543774393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.867834427253922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3766308279665815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1728557617061527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42625317853846173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2020979027112046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.585318746613469, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1440171470497454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21951380187175695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9108228587714348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7977403678507717, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5070299861381209, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8995264353585497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7035582578088446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12872842192855227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.059510210771585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20742501588858886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3817514399790689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3766308279665815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1728557617061527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42625317853846173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7728524135945434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.720961233461112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42823403487166073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9446900014142641, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44117858390560305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8006905715302284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2094596585558668, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3224148069184574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7035582578088446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5133597723375758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.073621735441008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20742501588858886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
species:
  - id: 40
    best_fitness: 9.178411787072054
    last_improved: 49
    created: 30
    members: [10001, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4438479250016485, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.23083852156221096, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6786970883855391, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3559428959212536, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3515386132402165, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1105552691585068, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5482452831177412, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.065704599044905, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.48340727466090216, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.982269732570295, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.15250655914439248, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.14653050448062832, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5709985834813727, enabled: true}
  - id: 107
    best_fitness: 2.3395213720775314
    last_improved: 90
    created: 77
    members: [10003, 10037, 10041, 10045]
    representative:
      id: 9934
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.22987325879359877, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.893718662036386, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5496398631969006, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.19132653444667316, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5341057532615343, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5737099167268547, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.44005644708991304, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.012504164637877, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.43845506112267674, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.646589187781479, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.011085793357301213, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.09969943547491425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8566010246466882, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7885549489664814, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.10291027873142716, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5363545694961814, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6606455616086144, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.17242780980936412, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.028376975989212516, enabled: true}
  - id: 129
    best_fitness: 3.523695129389324
    last_improved: 98
    created: 90
    members: [10036, 10038, 10039, 10040, 10042, 10043, 10044, 10046, 10047, 10048, 10049, 10050]
    representative:
      id: 9942
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.08715489618089589, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.5116393852289334, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4342098561983205, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5373219499739491, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.07740354393016682, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.590847636543075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.116556525658648, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7728877992517352, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.05829853283690917, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4896793663927348, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.228311142852897, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6039473150254089, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3267871875143167, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2426879841868215, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.679150440522768, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1419697541403613, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2133420293184458, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.24779776542982557, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.08598187637586346, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.22496688314516924, enabled: true}
  - id: 130
    best_fitness: 6.889708259554714
    last_improved: 92
    created: 91
    members: [10051, 10052, 10053, 10054, 10055]
    representative:
      id: 9949
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.179748666195537, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.30594650767804443, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.17698921614540641, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.050364609863609244, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.476638226177002, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.596320607159435, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8234769215310007, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.9205984433012686, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11683898976559992, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2075281497506125, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4496192782302321, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5998254626839645, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.904854979733838, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1947364635292925, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5826654419987527, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.1093203078815202, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5067304515692392, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.43156083477079277, enabled: true}
  - id: 136
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 96
    members: [10056, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7250390568378373, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.7613325587927924, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.94577773473919, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4828733525863823, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.42074722849948065, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5459686864837738, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.268041394407103, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7229517568968733, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6761822851965376, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6582658636159978, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5457617022586124, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7945789742695392, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.3848423169894728, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7840972345374808, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4297003668014335, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.9198364724887327, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5311329471705266, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.09462193516811776, enabled: true}
  - id: 142
    best_fitness: 1.6898265817498626
    last_improved: 98
    created: 98
    members: [10000, 10002, 10011, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.18572253236906527, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.819973751930794, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1757634119152066, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.23820682274645594, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.616665241892661, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9855121712585135, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.16094083966219003, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8939401453884726, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.16122666323345686, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6582543481167697, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.31768076621591024, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4236490131236378, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.09138724422764549, enabled: true}
  - id: 144
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10057]
    representative:
      id: 10057
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.010087067466274552, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4714155159508602, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5134181067166645, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.582504407401399, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.117080646921888, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.09991160302430768, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.08506746952477127, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3331115469050636, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7268608021587013, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3838945997000631, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.941488361220767, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.277661764528518, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7637918785909926, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0524804218857655, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1947364635292925, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6928777034252657, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8051339626617995, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.373126723026665, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4506023350875825, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8998912327945757, enabled: true}
champion:
  fitness: 9.178411787072054
  generation: 49
  genome:
    id: 4904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3416850195182253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21974475678489042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.050364609863609244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1174606538540557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17927052821070427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6702527211711329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6047744038625742, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9533640843409029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9676506921916189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12216965928979114, enabled: true}
history:
  - [0, 0.9545600644551135, 0.012112387497778014, 0.09711189006209585, 0, 6, 4, 6, 20, 0]
  - [1, 3.0415918442928525, 0.0833510551742574, 0.36918818722078545, 0, 113, 5, 6, 20, 0]
  - [2, 4.001088418271373, 0.21520111907877731, 0.6084169830467264, 0, 279, 3, 6, 20, 0]
  - [3, 4.001088418271373, 0.41656028622452673, 0.7239222007612277, 0, 300, 3, 6, 20, 0]
  - [4, 4.001088418271373, 0.2747514435799634, 0.6355677448852928, 0, 400, 4, 6, 20, 0]
  - [5, 4.001088418271373, 0.2771938779066003, 0.565873948458436, 0, 500, 4, 6, 20, 0]
  - [6, 4.955266624794559, 0.5733508641709608, 0.8395368705554858, 0, 692, 4, 6, 20, 0]
  - [7, 4.955266624794559, 0.4154455195738953, 0.7732811597673335, 0, 727, 3, 6, 20, 0]
  - [8, 4.955266624794559, 0.39215212884574396, 0.7730609094688699, 0, 857, 5, 6, 20, 0]
  - [9, 4.955266624794559, 0.543514976863754, 0.7818247970794158, 0, 926, 5, 6, 20.01, 0.01]
  - [10, 4.955266624794559, 0.5241511257754928, 0.8618624539511548, 0, 1013, 6, 6, 20, 0]
  - [11, 4.955266624794559, 0.5337613355600132, 0.9589327204985064, 0, 1129, 6, 6, 20, 0]
  - [12, 6.260301163399898, 0.5259629113558582, 1.1703350505565766, 0, 1219, 9, 6, 20, 0]
  - [13, 6.260301163399898, 0.6138875315420393, 1.1898385656676373, 0, 1310, 7, 6, 20, 0]
  - [14, 6.260301163399898, 0.6340488175736892, 1.0998369559794465, 0, 1420, 7, 6, 20, 0]
  - [15, 7.1763709385605, 0.6360321244405589, 1.2908964641514171, 0, 1513, 8, 6, 20, 0]
  - [16, 7.1763709385605, 0.6225856084784417, 1.166655029855202, 0, 1617, 9, 6, 20, 0]
  - [17, 7.1763709385605, 0.558376321951075, 1.1030888366093952, 0, 1707, 10, 6, 20, 0]
  - [18, 7.1763709385605, 0.5937405307359166, 1.1104396944254764, 0, 1815, 12, 6, 20, 0]
  - [19, 6.992999546610879, 0.6378908934670033, 1.1957283757297306, 0, 1932, 7, 6, 20, 0]
  - [20, 6.992999546610879, 0.6646942771683827, 1.1523113845632758, 0, 2012, 8, 6, 20, 0]
  - [21, 9.0750109569392, 0.7837421500525494, 1.393352979243947, 0, 2127, 8, 6, 20, 0]
  - [22, 9.0750109569392, 0.6239644432374899, 1.3208541589550074, 0, 2211, 9, 6, 20, 0]
  - [23, 9.0750109569392, 0.6567898079370417, 1.3088330869943843, 0, 2311, 9, 6, 20, 0]
  - [24, 9.0750109569392, 0.6615239423534226, 1.307867633645811, 0, 2415, 7, 6, 20, 0]
  - [25, 9.0750109569392, 0.6997783354957136, 1.29649258192707, 0, 2517, 9, 6, 20, 0]
  - [26, 9.0750109569392, 0.5929179162264079, 1.3690566160243898, 0, 2609, 7, 6, 20, 0]
  - [27, 9.0750109569392, 0.6398886401592163, 1.2959437854349158, 0, 2716, 7, 6, 20.01, 0.01]
  - [28, 9.0750109569392, 0.5812576503829304, 1.3896400894122813, 0, 2800, 6, 6, 20, 0.03]
  - [29, 9.0750109569392, 0.7234697038476642, 1.4390079618904803, 0, 2900, 5, 6, 20.01, 0.01]
  - [30, 9.0750109569392, 0.5935918115721374, 1.3755976412279096, 0, 3000, 5, 6, 20, 0]
  - [31, 9.0750109569392, 0.5670229293701778, 1.338125848243094, 0, 3100, 7, 6, 20, 0]
  - [32, 9.0750109569392, 0.6480498289907233, 1.3140843369188098, 0, 3200, 6, 6, 20, 0]
  - [33, 9.0750109569392, 0.7126311336939274, 1.373975200009428, 0, 3300, 7, 6, 20, 0]
  - [34, 9.0750109569392, 0.6856946434273534, 1.43005548000127, 0, 3400, 9, 6, 20, 0]
  - [35, 9.0750109569392, 0.7925525279020988, 1.4997552560462792, 0, 3500, 8, 6, 20, 0]
  - [36, 9.0750109569392, 0.5996239804433476, 1.284586091940737, 0, 3600, 6, 6, 20, 0]
  - [37, 8.044700473401225, 0.7379530154189641, 1.3630336142141726, 0, 3730, 9, 6, 20, 0]
  - [38, 8.044700473401225, 0.7387600293814743, 1.4047806773476224, 0, 3800, 8, 6, 20, 0]
  - [39, 8.044700473401225, 0.6189327101439028, 1.2026031085275704, 0, 3900, 8, 6, 20, 0]
  - [40, 8.044700473401225, 0.7466304118849908, 1.2396643413887245, 0, 4000, 8, 6, 20, 0]
  - [41, 8.044700473401225, 0.7511184667659387, 1.3221516710695989, 0, 4175, 7, 6, 20, 0]
  - [42, 8.044700473401225, 0.7672091607756777, 1.1216823569074073, 0, 4200, 6, 6, 20, 0]
  - [43, 8.044700473401225, 0.811867851992667, 1.1878702843202538, 0, 4300, 7, 6, 20, 0]
  - [44, 8.337965316349973, 0.9072475410269957, 1.3951169936394958, 0, 4492, 8, 6, 20, 0]
  - [45, 8.337965316349973, 0.7099824348152403, 1.1626189198352948, 0, 4500, 8, 6, 20, 0]
  - [46, 8.337965316349973, 0.6993509413643697, 1.145995427151987, 0, 4636, 11, 6, 20, 0]
  - [47, 8.337965316349973, 0.6694882805672533, 1.1608967101542564, 0, 4731, 8, 6, 20, 0]
  - [48, 8.337965316349973, 0.6084450131187515, 1.1687176652681033, 0, 4844, 6, 6, 20, 0]
  - [49, 9.178411787072054, 0.8029234634875931, 1.4386110057778254, 0, 4904, 5, 6, 20, 0]
  - [50, 9.178411787072054, 0.8689059943745915, 1.5457349116684151, 0, 5000, 4, 6, 20, 0]
  - [51, 9.178411787072054, 0.8567239763530765, 1.4641434734959269, 0, 5100, 10, 6, 20, 0]
  - [52, 9.178411787072054, 0.9510031191227086, 1.7233731394815603, 0, 5200, 10, 6, 20, 0]
  - [53, 9.178411787072054, 0.8931840533760489, 1.4152834377498367, 0, 5300, 7, 6, 20, 0]
  - [54, 9.178411787072054, 0.9027824149143506, 1.3632296380558089, 0, 5400, 10, 6, 20, 0]
  - [55, 9.178411787072054, 0.8673297593444615, 1.4890365348441459, 0, 5500, 11, 6, 20, 0]
  - [56, 9.178411787072054, 0.8279227012329511, 1.4051398275186906, 0, 5600, 10, 6, 20, 0]
  - [57, 9.178411787072054, 0.910014907425119, 1.4953710482339075, 0, 5700, 10, 6, 20.01, 0.01]
  - [58, 9.178411787072054, 1.012184401023034, 1.4184199723714281, 0, 5800, 9, 6, 20, 0]
  - [59, 9.178411787072054, 0.9298866352176195, 1.4349603237349642, 0, 5900, 9, 6, 20, 0]
  - [60, 9.178411787072054, 1.072760393501102, 1.4731874596228771, 0, 6000, 9, 6, 20, 0]
  - [61, 9.178411787072054, 0.973947173383912, 1.2932773230104826, 0, 6100, 7, 6, 20, 0]
  - [62, 9.178411787072054, 0.7933587488717138, 1.2148876464447418, 0, 6200, 8, 6, 20, 0]
  - [63, 9.178411787072054, 0.7886530574253297, 1.2534340261638297, 0, 6300, 7, 6, 20, 0]
  - [64, 9.178411787072054, 0.6464390510507012, 1.1916908311517314, 0, 6400, 8, 6, 20, 0]
  - [65, 9.178411787072054, 0.8379982765038794, 1.255142119589752, 0, 6500, 7, 6, 20, 0]
  - [66, 9.178411787072054, 0.7717544374694357, 1.205600019009476, 0, 6600, 8, 6, 20, 0]
  - [67, 9.178411787072054, 0.763036611635444, 1.2364086411921964, 0, 6700, 8, 6, 20, 0]
  - [68, 9.178411787072054, 0.6955890922282864, 1.2601798224198224, 0, 6800, 8, 6, 20, 0]
  - [69, 9.178411787072054, 0.7792116443244029, 1.2229273214843697, 0, 6900, 9, 6, 20, 0]
  - [70, 9.178411787072054, 0.678296777366404, 1.2816816171412746, 0, 7000, 9, 6, 20, 0]
  - [71, 9.178411787072054, 0.8779644611776177, 1.2971715770946033, 0, 7100, 9, 6, 20, 0]
  - [72, 9.178411787072054, 0.8313858991753666, 1.2806058908589044, 0, 7200, 9, 6, 20, 0]
  - [73, 9.178411787072054, 0.7848419515352897, 1.196080308407652, 0, 7300, 8, 6, 20, 0]
  - [74, 9.178411787072054, 0.7522427022895632, 1.2672034608782743, 0, 7400, 6, 6, 20, 0]
  - [75, 9.178411787072054, 0.7674554998291062, 1.2342436745929537, 0, 7500, 8, 6, 20, 0]
  - [76, 6.121895429005897, 0.8327870055172794, 1.1937385454855038, 0, 7605, 6, 6, 20, 0]
  - [77, 6.121895429005897, 0.5946281813725167, 0.9873316190486104, 0, 7700, 8, 6, 20, 0]
  - [78, 6.889708259554714, 0.7588729940785731, 1.2185653889645434, 0, 7816, 7, 6, 20, 0]
  - [79, 6.889708259554714, 0.6734620233498977, 1.0415889691397409, 0, 7900, 9, 6, 20, 0]
  - [80, 6.889708259554714, 0.7770180780766077, 1.032206484721329, 0, 8000, 8, 6, 20, 0]
  - [81, 6.889708259554714, 0.8389344807429137, 0.9918353177862517, 0, 8100, 7, 6, 20, 0]
  - [82, 6.889708259554714, 0.7754916432072008, 1.0591243883376216, 0, 8200, 7, 6, 20, 0]
  - [83, 6.889708259554714, 0.6993677129039624, 1.0571864528533068, 0, 8300, 8, 6, 20.01, 0.01]
  - [84, 6.889708259554714, 0.8105670713643057, 1.028137471134155, 0, 8400, 10, 6, 20.01, 0.01]
  - [85, 6.889708259554714, 0.804556660453483, 1.0476540500606146, 0, 8500, 10, 6, 20, 0]
  - [86, 6.889708259554714, 0.6627289154629747, 0.9796571126285493, 0, 8600, 8, 6, 20, 0]
  - [87, 6.889708259554714, 0.7537319197534943, 1.0110859355652086, 0, 8700, 9, 6, 20, 0]
  - [88, 6.889708259554714, 0.7536331300853898, 0.989458928848532, 0, 8800, 8, 6, 20, 0]
  - [89, 6.889708259554714, 0.6045389015726668, 0.9681945808365006, 0, 8900, 6, 6, 20, 0]
  - [90, 6.889708259554714, 0.5727495809806255, 0.9438802324960114, 0, 9000, 8, 6, 20, 0]
  - [91, 6.889708259554714, 0.6167594172459196, 0.9695780659712709, 0, 9100, 10, 6, 20, 0]
  - [92, 6.889708259554714, 0.5559905478246603, 0.9571525348227194, 0, 9200, 7, 6, 20.01, 0.01]
  - [93, 6.889708259554714, 0.6567644330066774, 0.9608871218062106, 0, 9358, 6, 6, 20.01, 0.02]
  - [94, 6.889708259554714, 0.5146153989348965, 0.9509084032766006, 0, 9472, 5, 6, 20, 0]
  - [95, 6.889708259554714, 0.5606206329890658, 0.9533859262706035, 0, 9500, 6, 6, 20, 0]
  - [96, 6.889708259554714, 0.5469310656180252, 0.925540269098732, 0, 9600, 8, 6, 20, 0]
  - [97, 6.889708259554714, 0.5034004653342641, 0.8944676860737515, 0, 9700, 9, 6, 20, 0]
  - [98, 6.889708259554714, 0.5978504420894943, 0.9344281338265867, 0, 9800, 12, 6, 20, 0]
  - [99, 6.889708259554714, 0.6373244071465782, 0.9500260655261155, 0, 9900, 8, 6, 20, 0]
# checksum 6524636f06282df6
