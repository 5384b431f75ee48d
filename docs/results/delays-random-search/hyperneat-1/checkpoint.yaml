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
  selection: random_search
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

rng: 17401061567480070721 10762566486267843247 10586846088078328967 16410415927702050781 1219569934032222680 17118740499184805680 11730279100725551864 9653922592645859267 6050828765714571561 267278813242260645 9886470978109666100 5382481449164702766 1064171065036917503 11158322399408838452 8229689589514027546 12200983870578741154 8718277134333186308 6847854075927713005 17751552416417181259 12433949633945547422 4213985588084256827 7519471084710071447 9770599536983348218 8979823283809864380 5117289431580773666 9530109902777776526 7449043056359010442 10354786022808641288 18199312614938066708 4201198830196283793 7201282207481416444 18339376472293320590 15634080214742031060 581576017719355700 9651419860576528021 12711301631030333074 7097512658448756007 8186795679280004209 7316802151592786892 15536016905646581327 14808313831121484831 8163952922311607005 4750534272406829563 2968792693673542786 3327147121123828215 2884535577043610127 5681225518104205758 4864600494036979793 6600155799615949278 2806862182045867808 2776950765886108017 5915057584580124624 7241966819435835197 16657500106781323190 12553712670352045287 4493584476142671918 2636910838470608084 4394156700622633232 196214091045565222 4550716029112651260 9614933856036067610 13800127746689616350 17327530761343999962 13018794592221064493 9296040069273476364 3247848222954211882 16094007169158523577 6353551265805790254 116221375632587686 12742508584814930220 10816650675458772398 5192288917859606869 7574563638026292235 769144008844105448 3939595600592961564 15822277042140357353 11368008025426007749 6251805250988275066 12787485320931071051 3675747226188578472 9684769986359040634 9296450353118920090 14848170550356879604 1405591464011746893 16835330085063704627 8566536783213711727 7830655218338670916 11213764843436502299 6541845701474294922 3739094868475965213 17152412218570541321 16361180959052926572 1234348615944228555 16658188259424691293 1596714100131786204 308780495429695502 6954692284269298014 14256823147337225571 2227300753254236197 7039703278814736570 553538420609201125 2329298333505855391 17208135399043368228 11869780747438068491 1660193635910546278 14421426591759452832 12844439884168636818 12865092441577542977 2836185267530954234 12825254326158516934 9341127777739121845 5491643278359725945 11189452403743785715 6484842205098599343 17945360419069579372 10440303917839547396 15839729781095561877 686573472249711509 16385524708720142886 8878006690758475023 17166713629375159186 12575130676906483762 10156730913282771659 15139000986325148634 5459337676436663212 12815511428298568999 14600501527584628722 12635217671221481286 16495756858041981737 14406016703458668490 9287071826305901940 17612350527007812348 2837999115346045378 11168478046032688170 9370693848079578307 17796516215837926152 7373398644080778146 10679556687184533097 8560637833014151071 10457840267351957556 7055776699345264545 16978710157159724797 2948203894225683068 15581223241043501667 13158590417811943820 1463350338358317039 13582055072902083241 8176567977498059774 1809920941414882391 17437864077924194182 2038721087348627430 16281671319140058028 11582877489649433036 18125807759200314844 16103617582822337774 6008296023969499004 12044688533476779713 15195700500686196611 14886732118363048112 883777963128299776 2559899882267922289 5976218553602475880 3242281803283944348 12477604428388697182 6614432092351562294 1191505062766901883 11229401152740164436 11032075144741290795 6804620279790821987 11737237399614645271 17916720570653155361 6802711136686713659 5506732258967128881 14978720059162045704 4550582280653772365 14845695276391724909 14655754861330114675 10348075262504524520 2663861339284023272 12573469047801596533 7207404136276801407 1248627737758731600 3649737556135819386 10295726018544893622 7380212652035902541 5702184466389899381 2533603535634945889 14633306478742279130 4807308172956977292 17578391817173436147 1826176625133458001 12483186309713274221 12285326940960755739 1043481899176182644 13902694016821797494 10459780853489676983 15051873779703040914 12067881445709546564 12324855734941689128 7568717174585835631 1987994996446208939 11872643116415314765 8564746734443914985 11312135467127999491 11970169318397516185 18012340117821405122 696894282599840829 15914392325544470342 15393887642732056834 17216588503272211755 15608992095727771971 2898039340273710913 6526301934900446940 163095698460739493 4574313103642856263 537400646935791404 16691337538139653068 9127772805626819253 409070869060539364 1266165010497431119 17180858361516419404 10107384978901747604 13300544067972680408 6020068987072161039 10159078022565788140 17222242828624600880 7933905651014002175 1173798286274413474 12766680907731911657 6254304075846953610 7557038035233476925 13020254665795852624 7543784126186955661 10450996795191828911 14162859000835825732 17396462898201095551 4717121529326573519 5960255775732020819 11213464652122983337 17228115931125293893 1131006769464308840 16133652018385817236 4830000681352824643 14971021364661915846 16136408466025948926 8987575876646084970 7762589840887383662 3850081897988521597 3235725486041386348 9714920597229613716 10933829982156635521 8297800647842932554 1445807865326646690 10075617320310106038 16545049262875813460 17312925877282341241 13913336180746047207 2741307845253795972 4502903137158408485 8337917363855953254 4742930253466587225 11459277194271212053 5931726084190786343 7281284569605794881 8121753803437833268 14298515321090347520 4467669465519068845 18129351827940914455 14965285591709780772 11160345144559618135 9123814112386320918 16417684879235558091 1675740061230210260 9833565656356306696 10865674283484628080 11255407606779609283 17979545765019639547 18445638560160075600 12369087667809577727 11178569730020614921 13053535120684000226 8678190659781200694 12274843132545507473 16343705393582280116 3921702000210531872 10811881954893797484 6919798722672379425 5806334996528553378 11595216139915951337 9959494606879058991 18259339845720769837 15190950648561640842 13316095720016119904 11177634787994948520 13221601426019253489 14050745798423391444 8086705481680754802 12888655699383405356 13179912275007694596 13470476900663084014 10847638967716421708 3598943323610952983 14269228874857518982 5429138307780948707 9928778051544682867 6624987331979609223 337988686360797645 10020086477428864146 15564991707811617435 1993540530621110885 10833086673401270253 10039566180996554677 12
next_genome_id: 10100
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07966332737339443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6990584042758325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3193985080234747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08408261489338753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3373325457071277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3690180861547294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.029144378679268224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23282429017189843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31115933304479504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6674997052746907, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14635880183573646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12403527538033776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8209546271451194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.196905710034601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8268944584394788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8221437792154473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6032983329250656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.851034693353651, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5845703290294766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.194756900635076, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0008622981444701416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2623909128590527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8122379332505185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2708836635477043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37685221211503794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32390672988917535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074692475824272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34886571611199346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6096138779284033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.059797413168280134, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.777436033899666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23352251266379032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6944417193473273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9030894015608502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48262829474643687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42045558385948256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6334301964316438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5941684966865919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43945360788887067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06576620849699588, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4133978944004262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9860684062279701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12920548334556048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12734681989857632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.055439463232199726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6333512426432313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.772478423574243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5862111017124898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7469950576755253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8678400092048786, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28385963342350107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12657131435352764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4740034380347051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4207065525371221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5171069892390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06259793317441842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7178420162780903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7347111798531416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.209332692121603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5403789634361886, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7585827608518385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4705053515980808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20648141621019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8641779080051144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3878275077021127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8718611246155412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.93508105460845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7596982029416572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4016000485728426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4550088897409139, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5385575882552076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5695884882427551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5714744429360039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9300641141633652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8065296929082924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16302055243737845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6704450509684257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5801675817067018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33152067138785646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9720042795825501, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8239956039184917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.98561741251787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7619325204381422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.461856324447504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7540653931966821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3437034241874999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3693150378045502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4240274156870951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9092172173243214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5733397170487347, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3067321265911105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7591980686476019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3183569828476558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.867431115684238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07187771947008992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22536608970118732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.00901242745845865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9960743596077459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8204245768532883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6652224088685585, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04512031979872866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6739685550996828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3349316896015997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4467872791851224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6243428486950673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6875898421221955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.819273014687528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7344456303594864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35664551253675314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34198953080808225, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2447666835584572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.02098530718975078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31563561658870776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10329381838279961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9204175410835964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38751811862345975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3795946429030337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23362347389879812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.213178397680597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14679724466219812, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4991505050484364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28173773900892973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6022909113587571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7964513552666572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8142881380393641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6498173962723146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.020113476967495325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36893347624654194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9170464033458006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21981118455323023, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7844671593044017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17814745672348087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3825868547270219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.755158143480207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9460737063732696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20435110449629956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.125926052947265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36840814125662535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7015083136986258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16295547710200164, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8909538896267288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21272828358883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27016268842400826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6888881593791816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44417959829112674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4360971992768583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3162964720900048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4137486625528761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4602288617474435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6362869134751536, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9141905740911451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6920344682055033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8144110553573758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4835753880068745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6234790662576963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.300639449029414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7546100051706561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30395555134406016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6754857073996372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22654967942122517, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8186831690796206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36610510257313345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.937246609238346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42549211514018026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6428727489832342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09227540707908477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9917054542141583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8683426043882558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3192743261899482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4257478229495024, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2295160528234419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7416077844263012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6180018194525168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03208927946347484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3223187786734263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6447584842911531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.057610103348856745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15987255551545876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6477857462694072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3233717263565221, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09726958090359927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21506089846653653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29921030194437703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18352987552545974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.012627356504875786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4831917115003814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7597863784975993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06432088170952888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5439628672971162, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7320999038085143, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6000221988385528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18022322778993405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5920087873558908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058024961192856495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2684595511622794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5119281731985597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9830278907174239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9295410429574769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2955214998948923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26893468356968886, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49848994179637884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2663476694791267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.975972517813146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3418088594652202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386456394283299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9671087770049756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4519593399887425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5795659056386795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4702084481263398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44968114678746063, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17635754325870168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1572491102984077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5594079387855744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6251304559640214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9369493016888137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30389496178166353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6714219624630005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.558723167339628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3920703749713985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8104671581960359, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9439286954537218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8844790601115886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5396242859278766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29228824353181304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5946359587222525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5970944668753118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42381881832328827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.048233538104358376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3916136595067583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6450449163230618, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4372471937377338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13362434763359077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7909397042863535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7136879962526892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7523740181217764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4923978855332398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6020069938194468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5454707833926038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5170383888027383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5868365538542315, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07410751644723712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8319748841750432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20812816382187305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4737622970794426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.501387590640024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2605949401381997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3738422859209083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6485929566985218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7461849093197752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5422424782331405, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3885839340530304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6743247780956534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.498556070600229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8051650158760304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5053266650114723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5938465637032713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3270298748461178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0063593465537785665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5819205255465845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3430813624189908, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8700000001630455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9106285894674866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09582621072538622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24445241449795696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5886470621057698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44506874582424727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.831223129829239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8503514034348989, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7755284644249711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9567189376378833, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.428662041423415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6008444124156487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7823961347851478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42435034622891843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0399287979728189, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.058698809546248176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5860318656109733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8192024401980127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23684312448342237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.309125500585296, enabled: true}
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
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4570423992205499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12328571646653308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4754752641121218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.056567106379858734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4387783553660183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13643719430778223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4221404462720699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5022679969198647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29686697763474856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7185772996714967, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7527216822090925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44501268248533354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21110545037005513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6083857875056149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8998776526962273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49921744506203036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8240481930095462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7345155829086716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23460026104170772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6244421734253824, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3259926967142228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565602553782538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5320203347457992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7334976473426298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46725741827087663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22628950313022078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7890418975942688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1933836801284219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6286776893306407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8057492794063807, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30749057534079416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3252569479360128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8692429112421234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6344421201465287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5769387164653204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4398643508266167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9741570446657082, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.853715213458947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1283710390837287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.022011234345260533, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8157901649530999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0664749221020855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7986188250893982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9494893250324641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6291319289974766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4815056445369261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08288330309396263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6503004928829712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3257402999079466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.971294951833205, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8753997393908883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13167394354395823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.967209593313096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12517814979866482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7436916932379987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13469074536261094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41601045598415065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9785722759849727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8488507587756042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.535218114372469, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21826556339686376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1217189718010232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2856673740135123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2424619692693728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07482089228393951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.274891960981841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9504466519643489, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4477548712126609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3586928157831637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12463015915275544, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05905639054229406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4378780860595528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06675161174886446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9973470995415312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9938098369229391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12550264358459984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9891262644712051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9050994902452527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3174119606917003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9747942795649993, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29065778089676764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9835248907460099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14873913049282272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8738918473401456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5141481011922098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8540221629743996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9512252491083131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09117003583174288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7013332149480553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4495411858456084, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40675272225575565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.020983756904546347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23051720596646508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3976327875496357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8804803663066008, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6589036620540949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47634011427094736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41004812567981275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12634833291420766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40931891368288165, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.729608764690892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6252118415244527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9891558681618275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35864614117031146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8460070125024892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44381657247643336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9072996045645809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5890002446622384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0499289456409473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8828875725393659, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.657702621625768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7520143007171809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8197694507359703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7832747154349402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46285099901265747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29972216344406477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5461027927921114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8539704319692598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4244673854806087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5363590781303156, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6879074211907334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.027618657365569677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.157113934299268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6534831103590601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15929740311496432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06799704769982506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.848348738018269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5234570661307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4414054650677619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10865192550294411, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34735870956995396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6376116240298335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8889051965942081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9204940961190997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.57608799906457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48204775058899174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.587550230798831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18582760323938863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4627300402846295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7803193966875166, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.011264517867687118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9577757640604505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5490196264380447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9584101502518485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03263897582132391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11515906953711808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9474537752663115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05361175077151836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3456817510293799, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6797513170658223, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0992504874360225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34381972637469205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3426159809778089, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1272448419469232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9843074368192524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030214412884486785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5306221428365321, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9871801851259596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9352636783399106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08517765262430221, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32891097636221445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28639410908634977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9586610952235111, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08219291705845744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9701149566949505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648515695729822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5072455633329214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9945010840255484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6289258133051845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.017488420087965917, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17627558277443645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.312287566379867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8504233813131272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5189807376308961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9598613573009778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1839223808954038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41399143953190065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3204794292146005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19193998411118018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8485140054227274, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8727244788401252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1951591803798145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21764124540599772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8967516182344255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.611212659905269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.605840166171888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3710540451776425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.024316345615423618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7785306030052854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1843734661928189, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1486823831758004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4678807309831996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10197190963490432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.740866449045287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0708710577996754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9290126718125211, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14491508599119052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9030772331983403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01834263649083301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7819502408654655, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.679029078734608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43183899048528174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5631041030192836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6950391800143847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9814070957311938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9008130717070848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.951082419339657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6708307347356672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18580626129946265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04375810463474683, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8583689301048243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9515344371961783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6381636346105786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8351900653908515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4475330713460628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29913790169143306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5785087964766278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3369949002791153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5083636575627171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10452377796601753, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3691359224843307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.772709102049755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2366107437051932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35948474033570266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3924964531033197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19144514890930875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6157884159575311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8732085574206303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9996249002377724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39915068983317514, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.397537966286039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7928979371274396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8077162813342915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9622796590782818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9735732140778202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22863611370636305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4645321264147524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3856865110409824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34925667241571823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2999513263727236, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11520038063472371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19255991088750313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3920608684692015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5426804054025176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5694720736041825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7389129878548197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6050528841541714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29966442960110107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3392791939216102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9406840309218487, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1735238657774958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13118513983220725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5887933028226995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35107114801474615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2170301116056137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.271625400377832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9210776383153751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.010573999395436129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28369609336922696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9245550023982434, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.310275224672927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6868222890845712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9619912040262726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6668759471615748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19498024230984035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8196820571185024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19091507774401806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.758893241777713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12782698244107116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19728283679319647, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6994759334134171, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37825201754366744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9731619286572808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6823264538828127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8972818647918983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34954620133146475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16233632791038843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2290205630063462, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5511075149934004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9519876836059287, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2767143547662432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7094194951450798, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2266047930781263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27130558090728707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2886291652330144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6528128881832929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7234218141119353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10596273648247623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8181072279640829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.987992844679167, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.027099935343733783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8310643073163535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9648603972720664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9714922870774012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03842688698102248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9308788031641104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5510627626884022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04494117256814767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38330679014915847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6801552931972847, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4731864983202454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09123689553699266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8305099922166372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7732002795412587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07499226043442975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3071563817677936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.965919388713502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.015090435208002795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3647831391219978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8102652334724576, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9172523362739471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.756834670096296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5922458115963631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7740489761540585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.319173777907763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15118893180987847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8903139924723538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5203131353317028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6790237647372668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9121820729539525, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5778081565597601, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4184995833332801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4685782898650941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8161163390337061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32165700141026177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5329690271595331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10011843124345954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6894421470747962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20737053425443985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15649220680172093, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8028026926577851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4569498712308362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30978136407270784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06089437274129983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3646191277631403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7475369643357272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4696496916912982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25481119684492004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30049271168056957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7410016924296612, enabled: true}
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
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3318063555604458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36535258486534006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8304271889848049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6064267581089988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9625679943555967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39238790868862594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2655711955025075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19419372616938868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7764396106497979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8150935265653567, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9001497783223054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6035263303694849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7281619276268689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8874811915304393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25395763744655264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19766461144198755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7519733968742093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35292922188740317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4871739132189967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11276230899981332, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009004531128123494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8295416223598708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9448693253875105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9340634420367233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17168274112479476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2595193227377701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8360839425773581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5791084798746235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4200773774559896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7046687556358426, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01946929114752094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.537623448792423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025853439703848347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03515779854835044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07403435040858608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.479293278994386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5347271018841901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8486758404775354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08983047771063069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9493892057478004, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8759245147965893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1820754831416742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13844531942699012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05144659616933356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9054614918880923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3073130242601858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16316955116537657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12549374517454193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7416663369086631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4471871872128452, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18525022568767802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5155894543152961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694413199922703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5804953521336438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8074032811259413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9631445453230323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8264202185521403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.634194966148828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.90606934346976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3513577320233805, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04888005374569082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4450057326325787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112047472730248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9379862658693492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3687225293260208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.810073383428985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.534548607361863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7098053136983342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5583026199883916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280941202939506, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30489285926403276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22030223355370926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22723011887353528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7564280634034006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5215462982546379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7641260926556932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7551385123097283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.743945805457003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5475248607421352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43815345518714266, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5374302763508725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5697786691585669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17105717421640665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9130667404563786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5409834443530208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15488569416516285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9104554270924323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36080217620846566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.060034587189350175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21942499609901156, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7312688988603422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7194333363354992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29807369630055325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19842178996906013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6576825135408699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8344744221286788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3194136650924977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8939572059665526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9623319632037215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12702507945271546, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7012479778277767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31049002490527133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8604368885594613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6052418430727042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7807050200312062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7382227464132585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6872458515623896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13663120171099452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.612408014680504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34739393800599494, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8233436503112401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4241401377514291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14157655423280668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13160053728053467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5142766976706306, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12136857660324973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10204419831933897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3245083129483024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7872782610862132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5769376758131113, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22389619247209058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3363723730029582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.003711685167885559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18466537174604936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5692757116680278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8978362812786502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7429103274008684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09135894532139277, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7918085124036367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7333822837382946, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28934116559379386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42131381767891085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9126419815829516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.812045157912493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7045734315128758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9692157565774191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08758725904273246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.764667834418471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4709840397039913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34928888828144755, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6333583694009672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10858404332899996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4074454290017584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11819259806146665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4556468521575734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9680207827612797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20075278168378685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5329680663990854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7782171832055074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19176871046504873, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28280052049371496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4014585528119081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9111633324251975, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46507920031600203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.605698305245667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7051946387440888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7979300806313883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44470821781320446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.639704979255552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.762116292400256, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8239125766455835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.141355322002652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.864650967069104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9412837047708558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42755169156923234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6556589355110001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10664212874615875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6485985376149639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2220195771267881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7757341527688826, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07144211948215551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32685033243493455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31085239372683104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4325959164538653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42101206549564063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14625564927440848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11307443379027338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9573862422285351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8480380817422084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8331113727667359, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037941545937787424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5661253735958192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8503686654938409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.754944861485688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0652643981539156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4067481691699881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.68134798693685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34998217972745693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.822773822060243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6786060702334837, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5750962766409866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7104256017948878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8466437772709876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7893700536485613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9537937582740408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.023737330769487697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04881105872801128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7060699885486332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7336960686124894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9107817220116496, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7158231987059855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16513528923866794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24856934121826546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09763979560179181, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34840349062544096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30850172339909854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6957867139144105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5837490363867188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4353731895352724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5571865780143166, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01094553873207782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6967617583779415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3453137808641191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8456077688806698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16876838490453827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5706159754401201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33543629676729303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3374399048879788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.635760117754512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9792067608347517, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1159417446149773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1385552186221426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7379273644178292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2396775323128153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20237323265560891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2322403478763695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6402218591212148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22458657280109207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.187554836304066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5260688188260814, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24262488999872867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06952808957885859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7178712181646512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9262860514480684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8652226615537411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22470925657590812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08395354362738328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3165839150131644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5572103114049054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7215539751099218, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43065037022401786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1528993673946344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6235246422787928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37443465012522736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2468901809846331, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10770809591774921, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23773233825992834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.029652015706394863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15722595777968973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.027253397246131073, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1341456705193107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06821643640761188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28282323250248176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7993661241770886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26232685355390384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10808337821903558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3958416489524361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5371904417068945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3204818662884543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5130877113688441, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03773507939059262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20572625297398894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8483439527678271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6927937412787621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43111477755719396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5476856544809847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9563007917864894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32497957459630133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6051146992514358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8017921675059785, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6831047264374202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9505101800852249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6308385603597892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47494570602760455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6639951391325096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.944103204375589, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9859281652697156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6079725723404623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08293504951416586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32463753999609746, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6969227984227169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6068283077582148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3759515063464529, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3893929378297656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014625067186163632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3588173041093121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04483045893809279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6719548289707362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6276138772581508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7028062718079411, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28415250867057007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7154712676485457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4859900707297964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8753239307136791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18788551762139716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47831159171290083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.894771061054686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44790800118587093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7333723758478494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8252659906941553, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9031583237733913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18542575103988046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8202740271139684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5869973027862152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9640551359215555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28497260843311767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25664755722581156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9648394076876468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3794777843149564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4508530979419936, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33997201944595923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9991698569393679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.006827287153645889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19659616267651514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5010324498843828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5614218989565452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7605861753440752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1833682183994203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6396207544192423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11075475573337346, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6233864680840437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7986358122766617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8015102872784028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.046860985758031326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2990633160800078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4792068469726498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0591405334777495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3450161450697631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9377387698977897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5430244141046734, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2748386435838599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.018337541538713698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47307370388145054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37934834136915274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8679503173533807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16860020445594692, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8591556941300169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.021301761489154192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21176370611647677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4103657559956071, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.648459832889478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8724277851925273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18467081152481502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.519294810731102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4095340312026321, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41218223387672426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7644722888753777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07607495157876087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04998131594928101, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.061413396982274104, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8924676096064987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6946233183435064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.919947856106905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04653343990169834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.061298771980939915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8738495394304719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22330127028339963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43564010761607186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11021974216733543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48320803110486477, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8136455497687407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9662487352308418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9264195405226991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9789287059346155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4415131003833499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4681271061859573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42687949626265365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18275859735537847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.874717171498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2679661915190723, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3225722759834182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1392538689844045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1955993573860928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08971324067587405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0700051071338994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7533132781882406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36141013205782624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8597450849856072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2541910894580677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2775602989746577, enabled: true}
species:
  - id: 0
    best_fitness: 5.699411074797313e-07
    last_improved: 31
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9951
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.17077454067966702, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.14138683527219387, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.033361167430136396, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.11288171259947588, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7764693530214679, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7447219391582147, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.12327382599253656, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.11318005284097898, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6404224453193843, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.09084376945802952, enabled: true}
champion:
  fitness: 5.699411074797313e-07
  generation: 31
  genome:
    id: 3153
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1814642291439943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5303993543484713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44690822314482515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6763907565656835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05438480298849524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9405155613643195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0037588659338800845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6793114218008067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.059806264478007964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47173068532485884, enabled: true}
history:
  - [0, 1.0132761401164784e-118, 1.0132761401164784e-120, 1.0081970297357826e-119, 0, 2, 1, 6, 10, 0]
  - [1, 4.192929100876594e-201, 4.1929291008765944e-203, 0, 0, 123, 1, 6, 10, 0]
  - [2, 1.6107987728086738e-135, 1.6107987728086737e-137, 1.6027245426513877e-136, 0, 202, 1, 6, 10, 0]
  - [3, 6.189846782574579e-163, 6.1898467825745785e-165, 0, 0, 340, 1, 6, 10, 0]
  - [4, 0, 0, 0, 0, 400, 1, 6, 10, 0]
  - [5, 3.284139628579496e-56, 3.284139628579496e-58, 3.267677672140601e-57, 0, 557, 1, 6, 10, 0]
  - [6, 9.060665521913764e-40, 9.060665521913764e-42, 9.015248366129291e-41, 0, 683, 1, 6, 10, 0]
  - [7, 0, 0, 0, 0, 700, 1, 6, 10, 0]
  - [8, 2.685988270524191e-240, 2.685988270524191e-242, 0, 0, 819, 1, 6, 10, 0]
  - [9, 1.2332816988671828e-283, 1.2332816988671828e-285, 0, 0, 994, 1, 6, 10, 0]
  - [10, 1.1364932831575426e-18, 1.1364932831575426e-20, 1.1307965390978133e-19, 0, 1007, 1, 6, 10, 0]
  - [11, 9.242236753330677e-155, 9.242236753330678e-157, 9.195909460328987e-156, 0, 1173, 1, 6, 10, 0]
  - [12, 4.748955759348146e-114, 4.748955759348146e-116, 4.72515131992653e-115, 0, 1284, 1, 6, 10, 0]
  - [13, 2.1857482750414575e-233, 2.1857482750414573e-235, 0, 0, 1302, 1, 6, 10, 0]
  - [14, 4.2081575154984634e-113, 4.208157515498463e-115, 4.187063861286772e-114, 0, 1460, 1, 6, 10, 0]
  - [15, 4.166511585621605e-72, 4.166511585621605e-74, 4.1456266842526765e-73, 0, 1547, 1, 6, 10, 0]
  - [16, 2.458411639048388e-47, 2.458411639048388e-49, 2.4460886960898447e-48, 0, 1659, 1, 6, 10, 0]
  - [17, 1.5922369686427453e-91, 1.5922369686427453e-93, 1.58425578069626e-92, 0, 1758, 1, 6, 10, 0]
  - [18, 0, 0, 0, 0, 1800, 1, 6, 10, 0]
  - [19, 3.591282206772639e-99, 3.5912822067726393e-101, 3.573280678843316e-100, 0, 1979, 1, 6, 10, 0]
  - [20, 2.4994187291760446e-63, 2.499418729176045e-65, 2.486890235599162e-64, 0, 2032, 1, 6, 10, 0]
  - [21, 1.81692030518953e-09, 1.81692030518953e-11, 1.8078128778875078e-10, 0, 2174, 1, 6, 10, 0]
  - [22, 5.789838327823308e-175, 5.789838327823308e-177, 0, 0, 2257, 1, 6, 10, 0]
  - [23, 7.709365596537097e-119, 7.709365596537097e-121, 7.670721916616386e-120, 0, 2344, 1, 6, 10, 0]
  - [24, 1.5815055160476693e-58, 1.5815055160476693e-60, 1.5735781201822513e-59, 0, 2439, 1, 6, 10, 0]
  - [25, 2.7190167975201983e-204, 2.719016797520198e-206, 0, 0, 2557, 1, 6, 10, 0]
  - [26, 1.088302026407983e-309, 1.088302026408e-311, 0, 0, 2692, 1, 6, 10, 0]
  - [27, 5.115113405967873e-185, 5.115113405967873e-187, 0, 0, 2762, 1, 6, 10, 0]
  - [28, 8.175728169016603e-45, 8.175728169016604e-47, 8.134746817370234e-46, 0, 2874, 1, 6, 10, 0]
  - [29, 2.1612297043495524e-281, 2.161229704360969e-283, 0, 0, 2978, 1, 6, 10, 0]
  - [30, 8.382459432262829e-201, 8.38245943226283e-203, 0, 0, 3069, 1, 6, 10, 0]
  - [31, 5.699411074797313e-07, 5.699411074797313e-09, 5.670842418329662e-08, 0, 3153, 1, 6, 10, 0]
  - [32, 1.6396872357083294e-30, 1.6396872357083294e-32, 1.631468200313861e-31, 0, 3204, 1, 6, 10, 0]
  - [33, 2.2506492527750977e-59, 2.2506492527750976e-61, 2.239367731844619e-60, 0, 3345, 1, 6, 10, 0]
  - [34, 2.8347549751606555e-40, 2.8347549751606555e-42, 2.8205455875603396e-41, 0, 3474, 1, 6, 10, 0]
  - [35, 8.890210081046025e-257, 8.890210081046025e-259, 0, 0, 3544, 1, 6, 10, 0]
  - [36, 4.964839476490023e-159, 4.964839476490023e-161, 4.9399781826478434e-160, 0, 3625, 1, 6, 10, 0]
  - [37, 6.130952270167801e-283, 6.130952270168351e-285, 0, 0, 3710, 1, 6, 10, 0]
  - [38, 1.5211945772821115e-301, 1.5211945772821114e-303, 0, 0, 3819, 1, 6, 10, 0]
  - [39, 7.693884998933708e-299, 7.693884998933709e-301, 0, 0, 3900, 1, 6, 10, 0]
  - [40, 2.3265394054131086e-242, 2.3265394054131086e-244, 0, 0, 4080, 1, 6, 10, 0]
  - [41, 0, 0, 0, 0, 4100, 1, 6, 10, 0]
  - [42, 2.426410646970256e-263, 4.072871399040669e-265, 0, 0, 4285, 1, 6, 10, 0]
  - [43, 7.206449341319508e-175, 7.206449341319508e-177, 0, 0, 4331, 1, 6, 10, 0]
  - [44, 4.170491944833093e-26, 4.170491944833093e-28, 4.1495870916632864e-27, 0, 4467, 1, 6, 10, 0]
  - [45, 2.890771437110306e-100, 2.890771437110306e-102, 2.876281263471413e-101, 0, 4514, 1, 6, 10, 0]
  - [46, 2.905684087869244e-36, 2.905684087869244e-38, 2.8911191636305005e-37, 0, 4601, 1, 6, 10, 0]
  - [47, 2.5855216289492494e-09, 2.5855216289492496e-11, 2.572561539171946e-10, 0, 4706, 1, 6, 10, 0]
  - [48, 2.970866442489172e-66, 2.970866442489172e-68, 2.955974787598364e-67, 0, 4822, 1, 6, 10, 0]
  - [49, 5.422716715488655e-25, 5.422716715488655e-27, 5.395535006899275e-26, 0, 4938, 1, 6, 10, 0]
  - [50, 0, 0, 0, 0, 5000, 1, 6, 10, 0]
  - [51, 0, 0, 0, 0, 5100, 1, 6, 10, 0]
  - [52, 0, 0, 0, 0, 5200, 1, 6, 10, 0]
  - [53, 3.565343479681261e-279, 3.565343479681261e-281, 0, 0, 5304, 1, 6, 10, 0]
  - [54, 5.5135763584895285e-43, 5.513576358489528e-45, 5.485939210225149e-44, 0, 5485, 1, 6, 10, 0]
  - [55, 0, 0, 0, 0, 5500, 1, 6, 10, 0]
  - [56, 1.0899007399680497e-135, 1.0899007399680496e-137, 1.0844375439614159e-136, 0, 5636, 1, 6, 10, 0]
  - [57, 1.0987316461900133e-202, 1.0987316461900133e-204, 0, 0, 5712, 1, 6, 10, 0]
  - [58, 9.774668359948275e-133, 9.774668359948275e-135, 9.7256722200321e-134, 0, 5896, 1, 6, 10, 0]
  - [59, 0, 0, 0, 0, 5900, 1, 6, 10, 0]
  - [60, 0, 0, 0, 0, 6000, 1, 6, 10, 0]
  - [61, 8.880826059880327e-77, 8.880826059880327e-79, 8.836310360710006e-78, 0, 6148, 1, 6, 10, 0]
  - [62, 4.102687241368175e-149, 4.102687241368175e-151, 4.082122263538949e-150, 0, 6295, 1, 6, 10, 0]
  - [63, 2.5174241262036635e-153, 2.5174241262036636e-155, 2.5048053794417582e-154, 0, 6335, 1, 6, 10, 0]
  - [64, 9.375128929561971e-160, 9.375128929561972e-162, 9.327644945678599e-161, 0, 6470, 1, 6, 10, 0]
  - [65, 5.733409349568133e-132, 5.733409349568134e-134, 5.7046702746099566e-133, 0, 6509, 1, 6, 10, 0]
  - [66, 0, 0, 0, 0, 6600, 1, 6, 10, 0]
  - [67, 1.233942738385096e-176, 1.233942738385096e-178, 0, 0, 6732, 1, 6, 10, 0]
  - [68, 0, 0, 0, 0, 6800, 1, 6, 10, 0]
  - [69, 0, 0, 0, 0, 6900, 1, 6, 10, 0]
  - [70, 5.4623644028842065e-39, 5.462364402884206e-41, 5.434983957768195e-40, 0, 7008, 1, 6, 10, 0]
  - [71, 1.4448785662453775e-123, 1.4448785662453774e-125, 1.4376360215587766e-124, 0, 7154, 1, 6, 10, 0]
  - [72, 0, 0, 0, 0, 7200, 1, 6, 10, 0]
  - [73, 9.826591108445612e-44, 9.826591108445612e-46, 9.777334702486976e-45, 0, 7311, 1, 6, 10, 0]
  - [74, 5.635442209176861e-17, 5.635442209176861e-19, 5.6071942006713634e-18, 0, 7432, 1, 6, 10, 0]
  - [75, 0, 0, 0, 0, 7500, 1, 6, 10, 0]
  - [76, 0, 0, 0, 0, 7600, 1, 6, 10, 0]
  - [77, 0, 0, 0, 0, 7700, 1, 6, 10, 0]
  - [78, 3.100316412405899e-299, 3.100316412405899e-301, 0, 0, 7877, 1, 6, 10, 0]
  - [79, 0, 0, 0, 0, 7900, 1, 6, 10, 0]
  - [80, 3.5256076999282536e-71, 3.525607699928254e-73, 3.507935369594979e-72, 0, 8007, 1, 6, 10, 0]
  - [81, 4.204668890625806e-85, 4.204668890625806e-87, 4.1835927233657124e-86, 0, 8130, 1, 6, 10, 0]
  - [82, 0, 0, 0, 0, 8200, 1, 6, 10, 0]
  - [83, 2.2484861687122606e-237, 2.2484861687122606e-239, 0, 0, 8312, 1, 6, 10, 0]
  - [84, 8.710736031585002e-136, 8.710736031585002e-138, 8.66707291937907e-137, 0, 8423, 1, 6, 10, 0]
  - [85, 3.5085194396732288e-102, 3.508519439673229e-104, 3.490932765319217e-103, 0, 8565, 1, 6, 10, 0]
  - [86, 2.341898255122703e-129, 2.341898255122703e-131, 2.3301593428290065e-130, 0, 8616, 1, 6, 10, 0]
  - [87, 4.61286092598813e-79, 4.61286092598813e-81, 4.5897386704781954e-80, 0, 8749, 1, 6, 10, 0]
  - [88, 1.1258797035592989e-261, 1.1258797035592989e-263, 0, 0, 8882, 1, 6, 10, 0]
  - [89, 0, 0, 0, 0, 8900, 1, 6, 10, 0]
  - [90, 4.251006774036804e-25, 4.2510067740368035e-27, 4.22969833522176e-26, 0, 9078, 1, 6, 10, 0]
  - [91, 4.31049494589585e-217, 4.31049494589585e-219, 0, 0, 9117, 1, 6, 10, 0]
  - [92, 0, 0, 0, 0, 9200, 1, 6, 10, 0]
  - [93, 2.0355756012647547e-110, 2.0355756012647548e-112, 2.025372150539188e-111, 0, 9314, 1, 6, 10, 0]
  - [94, 1.4902053419320645e-39, 1.4902053419320645e-41, 1.4827355939315755e-40, 0, 9415, 1, 6, 10, 0]
  - [95, 0, 0, 0, 0, 9500, 1, 6, 10, 0]
  - [96, 1.8336705334655174e-13, 1.8336705334655176e-15, 1.8244791445907828e-14, 0, 9659, 1, 6, 10, 0]
  - [97, 2.862573987281721e-119, 2.8625739872817207e-121, 2.8482251551335176e-120, 0, 9752, 1, 6, 10, 0]
  - [98, 8.435696629827153e-201, 8.435696629827153e-203, 0, 0, 9817, 1, 6, 10, 0]
  - [99, 2.04858464791159e-204, 2.0485846479118541e-206, 0, 0, 9974, 1, 6, 10, 0]
# checksum fnv1a64 e1f439879fd43642
