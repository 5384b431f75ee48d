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

rng: 16199363206949158180 16785391145970449607 11128074761721056808 2570312895682136594 12496477427897562466 17435385454879364438 7478178214638783845 1889366736619867971 15473579260312497795 15471678019327799212 138197228831435650 10822784804014306601 15753014665195306790 9452373002356360062 16728317008461473139 6948396932831095384 17647118687018948070 2747036124212798780 18111966850921957649 6168067135651639401 11232958025758312997 4684078979992685890 17375523756053476459 7056637406238593527 10773135591490944983 1466437356383680036 13487799650713349819 6876478351087230837 6102446057368727840 9667179798009767610 14204318092137179380 1057841566257926121 17539885399713372393 9916969192781779394 9351926375920843744 10137661967827236251 17973585844556881185 12255129189465155743 15755605691608988566 9760990506483459643 6413366125810648641 15985024759214452303 9511459325262310875 9822654785686804143 8768363041352092499 4481514183160744033 3680320488737980011 9195431777971870498 8813953158617449302 2450285942716959330 6016023506752361134 7637583110056522944 12368751133782671059 11569219804269738397 7048480489091937586 506458743531880801 12349779686391548982 16353241077301862442 16737058631262387389 11131735974428706900 8090978270732620617 14676156994104652460 10763084514835819748 2395756265209208641 16635982337406554238 4214805063314920518 10412073701081481081 3794189658659115304 10544835084744055919 8189054724740349158 752142364395527068 13842057321498722297 3217121062039075349 16837204226013967897 10464779009238375604 1918505074384637944 11397204661281016236 425961077501861091 6384933243659453175 10583045298236758154 12655085476215027061 17260340691114739060 18004530824762974948 12180663413720159740 16278923327409002015 12468997944986594876 6451781513510759882 12881105164625499975 12311602103862367021 14652953639880453476 16057216544818566203 1908759934700894471 11244687524243670206 12251138334694118620 8693590480759680584 17928700625899324877 5611319522795395395 5860030210407783568 5010456601565322429 17913913712035561301 1958049011654531325 2028683604015839958 6989123877959307117 10042414885734018723 4906659637622967539 11973247617271034538 5342702574297863065 838019658603029075 1240464597435234650 10331119926270435 7779736312058423073 13437163105203774930 6273534701070863119 14855245757809745279 1714387602185901590 13827191506724988054 12316749479346452307 17764120783206201119 6805546617642591692 7495637043401075296 11574799562512925091 15860316145104312353 8922998333436295856 8467459536387502547 397946880098898169 17047080820691881551 7066146969697435854 16970612514907132480 13252507279090703792 17066076797500362340 6131372515437057304 12783837582183141512 16587308387865571406 5666519101590933371 12112778953271144962 12052463601563857754 17913152740788802895 13334788450459395291 18156486568813525617 6610831469954993753 199820942567609773 6142999055518635646 6340283332237502126 17441153457417288109 2666391054978865743 12583228496538010965 11757243839146757125 5241121513531340998 8616520677910564740 359191401096788990 934890450206316796 5257008934037950530 4551679941880349185 9163488801111530605 13067992859731149897 13477219521052794394 13014969256726632022 6182036111679055670 2392280161969088393 10897459987703182199 14013175421981993238 6651552850806550565 1173828244118660996 12743869204019305411 8762264096253443805 1010278369237859466 10702271388617287079 3692259832918694404 3337208039043752200 8758429966456685434 3533355277294620562 10613565914157099097 4537170522873061615 15620155298519513340 8305740357424284902 11065621417612679309 17607234612440126026 17186902110139242680 11130719017374209060 5503262508551054749 14071883148420527465 3371382332346534548 1012737030689947241 7717082233848331884 10627951396076790977 18289548451136343525 3753526198246796097 11664989098477755285 10934112854032440428 1836220112888972933 17384107062670536247 4295973632528853139 13437263403408802949 13392430021204044707 14526655794492317923 18286736675709473840 6736337054742132884 3327135337345862342 4082766010320588099 17233001632155864130 5556558039859386696 12819388583179602229 18260218482573497871 897403702713340991 2447483594570222292 2144503893904735915 10364287145485350331 4477200143215895489 8044247175423409973 6665775106372520355 17882064628904101607 9894110126755597229 10032181339377266048 15527916871192652071 15553718752646609270 10169692171171190521 15610694300750230903 8430428456053163289 2536288471662622679 16355434633542421177 10686555538865937526 15055346060155864406 6484682130865273255 17959302230070099795 8594381822109785478 8995221623350569172 3163590075509798871 18139663802269130979 16571214425969691722 1649478658567665859 12031972784241024780 13044829982040229361 16064371650324845614 12899101164561988569 15468226646428589379 9014957486082812097 11299845302345731346 4926741900493003064 16417452198899584309 3441306051600307275 9045883330124046344 17090792943807289915 1789361448533553397 15699964544638699938 1867433371512723268 3265652532879328054 13351262565628337592 8473981431554246137 13025183999209477544 5048797448581445230 11797379752878624497 6821579084689582578 18145161846186766874 2413752870286283279 693933695806746274 5654629417001665608 13249345556300089276 7285686409086601762 8149655590250784754 3209662058772043612 8995833409087363121 12946864694708634352 11803147362664969966 3308438904904816837 16765390092446131743 17018858623723991136 16020036900950910490 15157170211540080182 8206342539138899086 3056939879485667385 4664883118864299358 2052695384099201615 4897949837834667715 3230017032365242089 966164161104760626 12908961665499752505 10472984428768851398 11725895015569900729 17768596989825750396 15588231792180368807 15294633164156550792 14532381458387682842 2493934868091910182 7819947202581140581 2586050951222490005 11187197444040329838 16696662852136507272 18188999567837039867 1797287790488930398 4547924616287097946 14397736432150251109 7570866181324762353 5904090575602217411 17517003233832066719 11587681532324375419 16996246608956452080 18169618975975987329 10796969216628576107 134537549577793600 7850802339503541702 10662263296679303782 17595175961751793134 3257780329947054575 3462383404039331903 11239687858895711358 15236336008259332478 9568846535257480967 9908882520201862712 6623725540155126270 2301275379738324838 11137009960764430739 11641104999505821832 242
next_genome_id: 10100
next_species_id: 138
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 6, 21], [10, 6, 23], [11, 5, 25]]
  splits: [[1, 5, 11], [2, 6, 9], [4, 6, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1578138723526856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7225399644135901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42485489755591577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6972782686306723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0169919447890146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.353554638566891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5990710011912938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35927043199987013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3738466623498364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3372925641638383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1049396655604311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00841426182051952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05019864981794955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7233906907100077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2637341718417794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.037615439844483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1578138723526856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9913776818619552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1980611117063224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6972782686306723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.861790444461554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0033612833463341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7394314175523198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35927043199987013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36951452164893883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3372925641638383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1049396655604311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3628878577886896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5618689411204706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7233906907100077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2637341718417794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.05230417140074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11209756596425913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9913776818619552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4562146138844734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9848864335942353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0169919447890146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8348279308423674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39441790713493957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23375812608902885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47260687032464643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20220578288764823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19128468862948683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4378972698006295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3628878577886896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05415095997088459, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7233906907100077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9497831878156919, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.037615439844483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40827636792443034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7225399644135901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42485489755591577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5215228604635053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6786663602867717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.353554638566891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5990710011912938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35927043199987013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36252785393565096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3738466623498364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3372925641638383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1049396655604311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4772289399477907, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05019864981794955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7233906907100077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2637341718417794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.037615439844483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.978088731353687, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40231796551733434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7225399644135901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4562146138844734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.571307280834172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0169919447890146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.029465961452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41438106571380795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.657632116094692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3738466623498364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5893921755013294, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20305589011289343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5419326691064549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2755400405040179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7233906907100077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2985817667267827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.037615439844483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8392833462641484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7225399644135901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42485489755591577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6972782686306723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0169919447890146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2984045151699817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7394314175523198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35927043199987013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3738466623498364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3372925641638383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18212008382373346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1049396655604311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1535984801582511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5618689411204706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7233906907100077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40690911077275027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.34719989999892, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5022913799205088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4956812860577385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4562146138844734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.571307280834172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.337161967200349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4192285653711014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2222212662888714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35927043199987013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5435699223819979, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05710819815342544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20305589011289343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3628878577886896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05019864981794955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7233906907100077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7583793378801913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.037615439844483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41830737053590195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7225399644135901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5127670427833753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6972782686306723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0169919447890146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.353554638566891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5990710011912938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35927043199987013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3663638744022345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2728983675544385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1049396655604311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00841426182051952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05019864981794955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7233906907100077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3768434635849223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.037615439844483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1578138723526856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35550089601306084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028969319181758546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.571307280834172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0169919447890146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.228513799606131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5990710011912938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35927043199987013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3738466623498364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3372925641638383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7768148330998115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00841426182051952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18302418690052535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33974707577110075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2506223717708465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.414922691175135, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5022913799205088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9913776818619552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7883536356324747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.571307280834172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0169919447890146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.353554638566891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7394314175523198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35927043199987013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19924420697735018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3738466623498364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3372925641638383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20305589011289343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3628878577886896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5618689411204706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11104927230111694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2637341718417794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.037615439844483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1578138723526856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9913776818619552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2387185222870152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8398901869924558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.089859256709142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.827098377167044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081584857236405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35927043199987013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3738466623498364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3372925641638383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8238216398695968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1049396655604311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3628878577886896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05019864981794955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7233906907100077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2637341718417794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.037615439844483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5022913799205088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9913776818619552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437429863592264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.571307280834172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0169919447890146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.353554638566891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5990710011912938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35927043199987013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3738466623498364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3372925641638383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1049396655604311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37570810948866606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3417321069298317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8252917276845472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8933239142451962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5006189697116108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0151100589253206, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15601497146358848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.732406107509063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43960462726409627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.103504384551561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.819183320415973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3440843658616656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.419721287545077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06864115506651133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.043938786782948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533215736213822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06393406120253098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7528766391963246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3732799593786846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3230154567604331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1713986715339768, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8748958586567281, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2099617797113191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8487502013452866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.1800714668071, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41880849354014793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.026368678408708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1866910505872705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.003234882193558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0840269793223847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14236138140287552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0397069488318973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5415421942965148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17741969950650835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.404017436665925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533215736213822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8693756335520224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3026224794020489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8051488689968682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6677469096859161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0485458024641037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8487502013452866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.1800714668071, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41880849354014793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5435967693705068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1866910505872705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.446253203079288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8323247753254495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11712470945768505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0397069488318973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06864115506651133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17741969950650835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4818081918745696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533215736213822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4008138315239491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38169584403041606, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3026224794020489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0717525558534553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6677469096859161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0485458024641037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8487502013452866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.1800714668071, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15601497146358848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1074859350081754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43960462726409627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.103504384551561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.934447611562509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6420234047822975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.419721287545077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7319871957141231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.043938786782948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.531826346651451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06393406120253098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7528766391963246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7731422225096047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.068729065627803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1713986715339768, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13401999478083543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3436616902803167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8487502013452866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.1800714668071, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20607437566528813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9049979686649114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43960462726409627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.4918205041343615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8859896386038373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18212540619550366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.419721287545077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06864115506651133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.683012550500327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533215736213822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06393406120253098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7528766391963246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3732799593786846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3230154567604331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7917109300230796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8748958586567281, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2099617797113191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8487502013452866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3435945348394833, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7388817393169871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.732406107509063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1866910505872705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.103504384551561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.819183320415973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14236138140287552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0397069488318973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06864115506651133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6706914539523857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.385273034618009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533215736213822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7528766391963246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.335575096197086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5279830601463797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1713986715339768, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8748958586567281, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2099617797113191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8487502013452866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.9341749412033473, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3407111116422876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.732406107509063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43960462726409627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.549457321042174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.819183320415973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3440843658616656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2249223710092993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06864115506651133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.043938786782948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8021674656098712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533215736213822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06393406120253098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7528766391963246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8242671334323697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3230154567604331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0594621636032708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8748958586567281, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2099617797113191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8487502013452866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.1800714668071, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41880849354014793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5435967693705068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1866910505872705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.003234882193558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.639112974958227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14236138140287552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0397069488318973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4628505419668917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17741969950650835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.385273034618009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.27767547008635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7528766391963246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3026224794020489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8148354320073823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8051488689968682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6677469096859161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0485458024641037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8487502013452866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.1800714668071, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15601497146358848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.732406107509063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43960462726409627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.103504384551561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5042332379160661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14236138140287552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.000079700225049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7169043759720795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.043938786782948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4979736223868758, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533215736213822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21638754054735065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0734298684695105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0474569223832113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3230154567604331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1713986715339768, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6545579408283186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0485458024641037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8487502013452866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5738446225646039, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7626266715826602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8252668967876895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7356683285036922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3231688016374669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8167584940350348, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.039953649317372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7460128038547693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7326422378933932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6755004935467621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4766786477750042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8431948872254462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.09030720416022, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33763743910340344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.626997634934678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3911824363777316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8522331233627785, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.305308418841271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41953336140303743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3337105414143826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2335929714078668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8252668967876895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7356683285036922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3231688016374669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.886019594288449, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7850026683452056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3858397912618146, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3038307341397108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2784675288200504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3208651317004323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5070819564529874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8431948872254462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7356683285036922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37411387499615745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4169188554018457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16367903068291617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.218666465725695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2383220549772251, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3575009380565632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2686638457184851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.286897563870495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8431948872254462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7356683285036922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16367903068291617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.53562031822553, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8167584940350348, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42580159504827314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7767254098668434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8875592996054799, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8431948872254462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7356683285036922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7476228028332981, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8229237601573324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16367903068291617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2383220549772251, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.685893067164372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14033735926486962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1124884063242364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5995090105411662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2310219492389678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8134840353829499, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8252668967876895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7356683285036922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15917842972912255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3231688016374669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5652637269783298, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37091934229797896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8167584940350348, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3783991539768983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48391694720672856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.887821255344437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8875592996054799, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0517551419999003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42642276450874284, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16367903068291617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7850026683452056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9935607523418358, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34068308662094976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41953336140303743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6615510403272822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7606026291721368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.172207272374372, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8723310707793693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33763743910340344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3231688016374669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3911824363777316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6014634849208745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3858397912618146, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1615352243285133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.215810752858463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38862943995591404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3208651317004323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8875592996054799, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3111329924786541, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5551236497403413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5562019018217061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16367903068291617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0865923850980308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21265863779324556, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7606026291721368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8431948872254462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8286969066498924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33763743910340344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0522085708818676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3231688016374669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.712658942716897, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09174733261219481, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.673397055542587, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37212689044168873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8875592996054799, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5908925070190945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7356683285036922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16367903068291617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47167416677042595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.352978327166947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2383220549772251, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5337084452225667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8224341626547487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8875592996054799, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8431948872254462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2843607000780515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16367903068291617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3560277022476802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2383220549772251, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0057668438251952114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8620680425226819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.56109473880316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47272377926801007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8042295591812643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7626266715826602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8252668967876895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5878636175050462, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6907743190357237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6562828466309546, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3231688016374669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9475550242049066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2889007207819796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.781647562316582, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24990692098387662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5835602396068429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8061890622144126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7606026291721368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6796782104085897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8286969066498924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33763743910340344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3231688016374669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2616655665992078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5853782827047576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3858397912618146, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.467979667452027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6960948713870587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8252668967876895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7356683285036922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3231688016374669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8735044935976782, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3783991539768983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7626266715826602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.721455965721703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7356683285036922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3231688016374669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7516684968142234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8167584940350348, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6109443046656029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7041350610900816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3208651317004323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8875592996054799, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8252668967876895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7356683285036922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4318899684109264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22454727935262558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2006027375340012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5922966065792405, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7184070793105428, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4650414606414806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1213044745092153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3804260587854175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38065747468910494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0907879782970182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5122241436325315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8431948872254462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8286969066498924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33763743910340344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3231688016374669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0133483637670682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.904179741579133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5954674194304388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3858397912618146, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07910505967656543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6118944483641764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.85804755792672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.015972005453367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0570786856856995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0317406140457184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7724319057579674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.163741575838588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11520103723306305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5623802998231396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3526329175441678, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8457436613696268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6449508908110683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.603058341279723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10177440000602878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6615229172362693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5970344710178055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7365716457113614, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29622586732343964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6118944483641764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4638709667498055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.194865040902358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0570786856856995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0317406140457184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8809903096300046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7388293491172244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4852038492081918, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7267087508849475, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.444453529276282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1916475880224926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6449508908110683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2801751637981071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.40575001981753983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6615229172362693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5970344710178055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6682902167244932, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07910505967656543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6118944483641764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.179325680440845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1605143590312332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0570786856856995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0317406140457184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7724319057579674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9624900347771859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43496901297082513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7267087508849475, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6676386379251416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0497592586028224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9274170766486158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.603058341279723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25423280281361915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6615229172362693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5970344710178055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6682902167244932, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19423251123736412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.967583969946489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.179325680440845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1110439774279388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6828554399212223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0317406140457184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7724319057579674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6834579727904275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43496901297082513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19515571847356378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3526329175441678, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4980231993698283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6449508908110683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.603058341279723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4177244862209207, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.037219339882727964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9002105138269421, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7365716457113614, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7160183018774041, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1121649656979056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.211459209747495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5259168198535739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4377422141160878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0570786856856995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4368981353910042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7724319057579674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7388293491172244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8706446638610655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4862236572249492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.444453529276282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3760107070216514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7203985546741825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8797790882286034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10177440000602878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6615229172362693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7851489971223707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8921561106093394, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07910505967656543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2084530447793238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.85804755792672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.015972005453367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0570786856856995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0317406140457184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7724319057579674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7388293491172244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11520103723306305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5623802998231396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3526329175441678, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0497592586028224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6312398061904838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.603058341279723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10177440000602878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6615229172362693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1947567982673512, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2901328209982719, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9580681071486868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1121649656979056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4638709667498055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5638720972682192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37849184338128494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.039169075267039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9436782392963085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6048236837166273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4852038492081918, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4862236572249492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8000895638968694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3760107070216514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7203985546741825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23414069675527638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8797790882286034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10177440000602878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1133320172381287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5970344710178055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7365716457113614, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07910505967656543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6118944483641764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4638709667498055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0542012894467252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37849184338128494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.039169075267039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9090077382332615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6048236837166273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4852038492081918, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7330171474283156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3526329175441678, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3760107070216514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7203985546741825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49551047713166285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8797790882286034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06981659296283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7138006259069605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5970344710178055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7365716457113614, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7692889333742332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.850155171228494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4638709667498055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5069014949863658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0059399200135986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37849184338128494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9884358583881128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9436782392963085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5921397967116402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4852038492081918, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4862236572249492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.444453529276282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5780310381997802, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7203985546741825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4469749046143679, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8797790882286034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10177440000602878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7138006259069605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.028210387825312155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9555873627184164, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07910505967656543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6118944483641764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.604148975626309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7463915353290984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5040579888706054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0317406140457184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7724319057579674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7388293491172244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43496901297082513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.14060278543516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3526329175441678, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0497592586028224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6449508908110683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5665321413340833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.603058341279723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10177440000602878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6615229172362693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5970344710178055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6682902167244932, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.656309911045689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1121649656979056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4638709667498055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5638720972682192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37849184338128494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.039169075267039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9436782392963085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6048236837166273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4852038492081918, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4862236572249492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.444453529276282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3760107070216514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7203985546741825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3485402863901005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8797790882286034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10177440000602878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5432583274330886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5970344710178055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7365716457113614, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12277380400226434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.334441104808439, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.467217362699662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5638720972682192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0570786856856995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0598786749237987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9436782392963085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.163741575838588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11520103723306305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4862236572249492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14946569629076217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4098028736149522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6449508908110683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.603058341279723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10177440000602878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6615229172362693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5970344710178055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7365716457113614, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07910505967656543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5411365600692384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.85804755792672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.015972005453367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0570786856856995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0317406140457184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.408496711546869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1593133938601037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11520103723306305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5623802998231396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3526329175441678, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8457436613696268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6449508908110683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08581913141143804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.603058341279723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10177440000602878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8571494093347429, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3925864133511237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6542536756260321, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07910505967656543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1121649656979056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5252796379579363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5638720972682192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0570786856856995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0317406140457184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7724319057579674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.963996926615833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48461420117565757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5623802998231396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.444453529276282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8457436613696268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6449508908110683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.603058341279723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.59165767513015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6615229172362693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1290056281277057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.197422365751493, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7378879749067995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9266746297065322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04058791107287418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3466627242826823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.463411998640282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.439687532944342, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45310481696541105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1507780428269161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1890781374367418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2186546026447893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.008799426287255996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2565388247514686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2416221689689446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.463411998640282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.79118666253523, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.75477021176293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.172180913526879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548654573189524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1968995218098724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.186878396175718, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2324501571382607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3262779542141034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8212804315034631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3473791403778802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40553017413717407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5189800409576828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.25571941799518, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7474643012730606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7378879749067995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2903390400419368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1439138078605557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5818544430985244, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8212804315034631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9254446477713701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1548575215210612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6166169362788736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.439687532944342, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.117671348465737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7378879749067995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8273474687841806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2903390400419368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4631478348165621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04058791107287418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3466627242826823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.42723194470937653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1548575215210612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.439687532944342, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11634317977789471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7474643012730606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4206754962983537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7378879749067995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3113030712067866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9886434364931664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5818544430985244, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04058791107287418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1042013496155696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9254446477713701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.463411998640282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6166169362788736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.942871252063857, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3198685186683396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7378879749067995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0887831112549682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9266746297065322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4581262665825012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21004251306968874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3466627242826823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.463411998640282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9544178218840709, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.821312321350748, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.766789931940382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42240817821718657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2903390400419368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7796286136854615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0001064676376407725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1172740579849825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40553017413717407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5189800409576828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 6.492329311225303, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.483935955673388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7378879749067995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9266746297065322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028450228846766956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42512122574010336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8247746599688841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.463411998640282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47255212099400035, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.439687532944342, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.766789931940382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1292511542191015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5716207990776543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6735233236867497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.019364812253399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2903390400419368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.671692888561954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.938375332698445, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7796286136854615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0001064676376407725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3473791403778802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3959454944428866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40553017413717407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5189800409576828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.213068539403112, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9428351924967866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.766789931940382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1505761918809423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4757261629067611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6735233236867497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42240817821718657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.336311402959508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73314400899565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7308527321962681, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7796286136854615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0001064676376407725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3473791403778802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2608346338684746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1677643181194535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7785660423722991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.25571941799518, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22279372979018075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7378879749067995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4182030892788193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4652567293365022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04058791107287418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3466627242826823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.463411998640282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.439687532944342, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7474643012730606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7378879749067995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8818049772177605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2903390400419368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5818544430985244, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8212804315034631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3290333121235549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9254446477713701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8145517502216169, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1548575215210612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6166169362788736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.439687532944342, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7000118802685722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7474643012730606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.5721793526071925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1292511542191015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0936003848748233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8873521197164497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4226431888567086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35484814130613174, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5818544430985244, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8212804315034631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3473791403778802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40553017413717407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5189800409576828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.25571941799518, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.766789931940382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7294472884461924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8211152590265208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18617197730479956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42240817821718657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.336311402959508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5018849875262734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0001064676376407725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2511787471557889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.463411998640282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5189800409576828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.25571941799518, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.748982469276726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7378879749067995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8732824073909848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9266746297065322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8515817950963832, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44185529110536553, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.635639066649758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.463411998640282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7570570557760314, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.439687532944342, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09174514912795373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.7378879749067995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9669072662174117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11908747079415603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6735233236867497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42240817821718657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9266746297065322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.225950902337702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15331413285736595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10293709224315152, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19524088799756156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3466627242826823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5469345896508147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5242198705953733, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.25571941799518, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2939389670174791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0137282800436997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29337432283546544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3232824279337598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4691996875014648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21904236988447273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5507958006582704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4597795825546855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.619209564683295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4470441435405046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.767581171575078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1225948993492876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3820091689853866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24309968814939453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7126004166988062, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2939389670174791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.345413700210478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43960462726409627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3440843658616656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3338400587929667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09927879338720308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2886311500134982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.473941239802936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.619209564683295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14167889084684948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4470441435405046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9733377558000869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1225948993492876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3820091689853866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24309968814939453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.757050872686002, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25497026064262096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1853921802103615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3440843658616656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8121343094147577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7991671124773079, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9165613403922017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7140849681465506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9602326384136546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14167889084684948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4941107050970397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9733377558000869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0851860749733406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0085255510585527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3561233577433234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.151645417849464, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45425334469391015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.553239065378916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43960462726409627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3012583789056551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.012071568459888327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4097311431412446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8397296316808938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7140849681465506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7919203745227299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14167889084684948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0563053301587866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9733377558000869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5499605466284482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.267525737420738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3561233577433234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.288024681094916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.151645417849464, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3015649864468652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0137282800436997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25497026064262096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2852140646638113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4691996875014648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49400012274887023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2886311500134982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2377843204080734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.255551394451107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.619209564683295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4941107050970397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.767581171575078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0851860749733406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.558386040533679, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3561233577433234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13303818406564621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.798921725337914, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.050774583484981206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25497026064262096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9125056391148894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3440843658616656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03012197777772202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2886311500134982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.293499924936892, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7140849681465506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2809904369761469, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4941107050970397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.767581171575078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0851860749733406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.558386040533679, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3561233577433234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.798921725337914, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45425334469391015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.345413700210478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23296229952078978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0720133182675737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21904236988447273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4097311431412446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7140849681465506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.619209564683295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4470441435405046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0407167295970683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1225948993492876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.21926309553512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3561233577433234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.151645417849464, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45425334469391015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.345413700210478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5310590881000696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3012583789056551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4691996875014648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4173206265103417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4097311431412446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4597795825546855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9602326384136546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0668297596741247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4470441435405046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12574761723539518, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1225948993492876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3820091689853866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3561233577433234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.151645417849464, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2939389670174791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5467459160822044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0491801273349433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8193349740497291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49400012274887023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8528359511278936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7945501312912326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3492899321329404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4470441435405046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7784330444847927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1225948993492876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.558386040533679, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3561233577433234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.798921725337914, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12237461971265051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0137282800436997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29337432283546544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9299765081157947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4691996875014648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21904236988447273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5507958006582704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0575725101114537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7320422197312504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.619209564683295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3994890128801152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4470441435405046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.767581171575078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1225948993492876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3820091689853866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24309968814939453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1014073798763262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.114007817647765, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2900921059224349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0137282800436997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29337432283546544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3232824279337598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4691996875014648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21904236988447273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6883052455992836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.473780573829839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4597795825546855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.619209564683295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1600357076911283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4470441435405046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.767581171575078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1225948993492876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3820091689853866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24309968814939453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4247384333745017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7126004166988062, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4779729193197898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.345413700210478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23571940639205707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3012583789056551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1408209155154797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0857361581590872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36351289118479735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2886311500134982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7140849681465506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7715928610478753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8374418694744085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0563053301587866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9733377558000869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1225948993492876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.21926309553512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3561233577433234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.151645417849464, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45425334469391015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29337432283546544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3232824279337598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5085044608865104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49400012274887023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5071810278460327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2377843204080734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4597795825546855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.619209564683295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4941107050970397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.767581171575078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0851860749733406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3820091689853866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3561233577433234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24428372451876545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7126004166988062, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45425334469391015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7557033990854685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2306885716142646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7910530078657241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3440843658616656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6613403337292767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5507958006582704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2886311500134982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8511436036373525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7140849681465506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.619209564683295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4941107050970397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7550103398378327, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0851860749733406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3820091689853866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24309968814939453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704421537833835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.798921725337914, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3763777201230101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6303903497073009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.664894954743777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7726092631623681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0097568638383652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3530527417753677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8515715786460075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0933294086636494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6031678931275544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2782868093182075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.121525225563505, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009834434354851374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41277716069789594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.742781289494917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6071792755058121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7726092631623681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24021819026663926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4558185879115302, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8830956117525598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.048710669920557725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0933294086636494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6031678931275544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04027466281455616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.121525225563505, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009834434354851374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3592371808172566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8349293532385625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.810827931287108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.664894954743777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.104204577660663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6858134049280155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24021819026663926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4558185879115302, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.048710669920557725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0933294086636494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.507114314433985, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2782868093182075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.121525225563505, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05467853765318553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30183781094402984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2663794375299333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28743032851404354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2663682728816175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4525733568917525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24021819026663926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1806986240025115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.048710669920557725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0933294086636494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6031678931275544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2782868093182075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.640297916194218, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009834434354851374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.355081080246924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05784133816691582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.664894954743777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7726092631623681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5370178837196022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.298540458175278, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5827989163769188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22077988517143754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.048710669920557725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04279007576376609, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1842221942024453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.188309016686886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6031678931275544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2782868093182075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.025694434039235, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.517962245943725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30183781094402984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.525146336254243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17591177460122176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.664894954743777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.185308427005997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7726092631623681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24021819026663926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2844118539139657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8993894557745659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6872084877293425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.552464274808879, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0933294086636494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6031678931275544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2782868093182075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.121525225563505, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32194044672190086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7300302127748289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.664894954743777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7726092631623681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7695633828477055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3530527417753677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8515715786460075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0933294086636494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.046001893745837866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6031678931275544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05259926929960044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.438696867939681, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3763777201230101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7300302127748289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05943292709727514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.009198213374703834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5722033547629626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7695633828477055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3530527417753677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.979422725562078, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0933294086636494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6031678931275544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10265252752162413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.397350264707197, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009834434354851374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8050717245384332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44767312779191837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7506649819952002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7726092631623681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0097568638383652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3530527417753677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.048710669920557725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0933294086636494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1580716939958189, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4571675781220574, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5259191421406353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.121525225563505, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009834434354851374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9620183745660671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8052059409844061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.697451167689832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8257177548336148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1385847431065026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24021819026663926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3357860381329294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1332414451545976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20410121691015692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.048710669920557725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0987399894909993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5830997155066409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20551266744490526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6031678931275544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2782868093182075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.480882403426325, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3763777201230101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4653399065206538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5407577960158688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.664894954743777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7726092631623681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0097568638383652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3530527417753677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8515715786460075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1518690885480116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6031678931275544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2782868093182075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.121525225563505, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0729392593345697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30183781094402984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.664894954743777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7726092631623681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24021819026663926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.640640329456849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4558185879115302, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.048710669920557725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0933294086636494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3035147887034693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34949398133417403, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.121525225563505, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009834434354851374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43814502960524915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.664894954743777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9506848307588194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7726092631623681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24021819026663926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4558185879115302, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.562304551223821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6800081175347584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.015719559508587062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.948910674994051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4011364488456355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2782868093182075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.121525225563505, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5930208768748564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2865901421944897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.664894954743777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8626548068357502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.556653731019374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3530527417753677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2856551918324444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8515715786460075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0443717425159305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9261614105284022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2782868093182075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.113871518027573, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3763777201230101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6303903497073009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.664894954743777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8504557473088081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.108944634950051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7695633828477055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20297515702908642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3530527417753677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07526257477969134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5643966830616222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8515715786460075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41877917680372184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0933294086636494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047022445882014985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6031678931275544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2782868093182075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 5.121525225563505, enabled: true}
species:
  - id: 45
    best_fitness: 10
    last_improved: 35
    created: 35
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011]
    representative:
      id: 9908
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1578138723526856, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7225399644135901, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5451798231592441, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6064771759675811, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.6892932190744254, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.353554638566891, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5990710011912938, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9635144737345271, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2721754240918585, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.17529608025670762, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3738466623498364, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3372925641638383, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0076168970068353, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.1049396655604311, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.00841426182051952, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3143794335825123, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1359743344597502, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9642243587362203, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.037615439844483, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9341108470972279, enabled: true}
  - id: 109
    best_fitness: 10
    last_improved: 85
    created: 82
    members: [10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019]
    representative:
      id: 9922
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.15601497146358848, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5435967693705068, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5982592184557824, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.003234882193558, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.8432184942171457, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4860455354802753, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0397069488318973, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.06864115506651133, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.17741969950650835, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.998423890517947, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.369040146244734, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.678485300572806, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7528766391963246, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3732799593786846, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.04397212896189984, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8843267663162, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4067422013837689, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2968833025331545, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.858391659990748, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 4.1893248337029, enabled: true}
  - id: 118
    best_fitness: 10
    last_improved: 93
    created: 86
    members: [10085, 10091, 10092, 10095, 10098]
    representative:
      id: 9927
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3763777201230101, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9435561915041444, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.03145251823261751, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 6.436622661302326, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.0005827393342797138, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7866979375201664, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.9524539733209982, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7672815559275065, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.425845003562928, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.12466718718797487, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2396647786370638, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5814948079043342, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9439328720238691, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.809077310506274, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2662724446663396, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3709353516956393, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.29660425788128764, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.604518411868725, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.010715194641162606, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5699564241564874, enabled: true}
  - id: 120
    best_fitness: 10
    last_improved: 88
    created: 87
    members: [10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10055]
    representative:
      id: 9938
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4036443614778525, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.914065613051506, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5593629744339104, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.11138698936314612, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2181265656761486, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.27846266241249373, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.35135237567262617, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.03210655133638757, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7951636351056562, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7606026291721368, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8252668967876895, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7124400732627142, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4805675289227415, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8880137398623601, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.16367903068291617, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.115595558909954, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6754992578465027, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.0755209348197663, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.47375916091982584, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3858397912618146, enabled: true}
  - id: 129
    best_fitness: 10
    last_improved: 96
    created: 91
    members: [10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07910505967656543, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.6118944483641764, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.211928438644838, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3162256656238307, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.015972005453367, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0570786856856995, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9593242814909733, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7724319057579674, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.163741575838588, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9394088537244949, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5623802998231396, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3526329175441678, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8457436613696268, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6449508908110683, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5619125909263697, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.603058341279723, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.10177440000602878, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6615229172362693, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7980794070917598, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7365716457113614, enabled: true}
  - id: 132
    best_fitness: 10
    last_improved: 95
    created: 95
    members: [10054, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070]
    representative:
      id: 9974
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3140631780322997, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.2778940620388988, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.380609683877022, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.766789931940382, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.730494855498469, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9456140692445119, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.30270239959340717, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.449070268075772, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.336311402959508, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.711571804077436, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7163394432386747, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5963456595351226, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.0001064676376407725, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3458008897728652, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.27845614406496166, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.37088222267494175, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.40553017413717407, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0440049570519254, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 5.25571941799518, enabled: true}
  - id: 134
    best_fitness: 8.32894891315426
    last_improved: 98
    created: 96
    members: [10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084]
    representative:
      id: 9988
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.45425334469391015, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.714749234494001, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0048893962390526, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.515899422573265, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.4528901458572685, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3440843658616656, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.0579205090934657, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.49400012274887023, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2886311500134982, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9167854649193121, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.7140849681465506, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9602326384136546, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4118766322908569, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4941107050970397, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.767581171575078, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1225948993492876, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3820091689853866, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.00498013515455864, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0505513192576241, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.6380494215828802, enabled: true}
  - id: 136
    best_fitness: 10
    last_improved: 98
    created: 98
    members: [10086, 10087, 10088, 10089, 10090, 10093, 10094, 10096, 10097, 10099]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5180769975779668, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9435561915041444, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.13152437058316824, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.806507381525582, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6214800623850847, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3770104343071736, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9978752250810223, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.41967918255100045, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.30135877317841864, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7711787763934004, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.317795872135033, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7570412485066774, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.28277772060068007, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.44953978930500627, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5378369401301232, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2126180265876982, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1998997859660139, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9070236919542334, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.09124035086954208, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 5.121525225563505, enabled: true}
  - id: 137
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10020]
    representative:
      id: 10020
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.15601497146358848, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.732406107509063, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.43960462726409627, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.103504384551561, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.5042332379160661, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.14236138140287552, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.000079700225049, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7169043759720795, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.043938786782948, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4979736223868758, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.533215736213822, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.21638754054735065, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.0734298684695105, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0474569223832113, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3230154567604331, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.1713986715339768, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6545579408283186, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0485458024641037, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8487502013452866, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5738446225646039, enabled: true}
champion:
  fitness: 10
  generation: 12
  genome:
    id: 1268
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9163704598763964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21595761915021272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.248264933395195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09304853212046947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44348772031707473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0312646478604321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9326911938634284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11789672922098698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7637349702208241, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.868434857817109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8284870333973269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8728810951565766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5237501852330981, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.608177896682347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09062249360504382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8097898534514827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6463209152163352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3033294808436393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3907655201087197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24689129223479428, enabled: true}
history:
  - [0, 0.5205183889036245, 0.006718528129294525, 0.05271585689799535, 0, 28, 4, 6, 20, 0]
  - [1, 0.5205183889036245, 0.0077308917277202635, 0.053822089430737186, 0, 100, 3, 6, 20, 0]
  - [2, 1.3060138974583562, 0.04763002987956945, 0.20067059804525977, 0, 203, 5, 6, 20, 0]
  - [3, 6.427146884975523, 0.18528115229124964, 0.896083206918146, 0, 360, 6, 6, 20, 0]
  - [4, 6.427146884975523, 0.332068751546773, 1.0156385003427073, 0, 402, 2, 6, 20, 0]
  - [5, 8.375803246125079, 0.4925655773131088, 1.4832401761234921, 0, 570, 4, 6, 20, 0]
  - [6, 8.575611629788499, 1.079255545833322, 2.0982036338989567, 0, 685, 2, 6, 20, 0]
  - [7, 8.575611629788499, 1.405670214781184, 2.3719543600491746, 0, 758, 3, 6, 20, 0]
  - [8, 8.695022824424917, 1.649149367564251, 2.4268499209682766, 0, 851, 5, 6, 20, 0]
  - [9, 8.695022824424917, 1.1978336308696558, 1.9190436077499178, 0, 937, 4, 6, 20, 0]
  - [10, 8.695022824424917, 1.525795148416438, 2.253185081622401, 0, 1030, 7, 6, 20, 0]
  - [11, 8.695022824424917, 1.1370210566381087, 1.8615715395500663, 0, 1114, 9, 6, 20, 0]
  - [12, 10, 1.4203991354539378, 2.3451136147764715, 0, 1268, 7, 6, 20.01, 0.01]
  - [13, 10, 2.2694233164790782, 2.55698071023887, 0, 1329, 8, 6, 20.01, 0.01]
  - [14, 10, 1.5587149143027952, 2.3061603241008264, 0, 1415, 9, 6, 20, 0]
  - [15, 10, 1.477462959964885, 2.238374783841951, 0, 1525, 8, 6, 20, 0]
  - [16, 10, 1.520840070071801, 2.323146937700823, 0, 1611, 8, 6, 20, 0]
  - [17, 10, 1.7091377876009437, 2.6012693099662005, 0, 1717, 8, 6, 20, 0]
  - [18, 10, 1.5181473228381435, 2.4819974292983087, 0, 1820, 9, 6, 20, 0]
  - [19, 10, 2.106763581304477, 2.8781377386069473, 0, 1905, 8, 6, 20, 0]
  - [20, 10, 2.1354253756921087, 2.9983045072334935, 0, 2000, 8, 6, 20, 0]
  - [21, 10, 1.7366805740053521, 2.744526752929348, 0, 2100, 8, 6, 20, 0]
  - [22, 10, 1.9525010159286904, 2.7393962973785912, 0, 2200, 8, 6, 20, 0]
  - [23, 10, 1.4112413982875247, 2.6611671518475526, 0, 2300, 8, 6, 20, 0]
  - [24, 10, 1.671200315653815, 2.70719563729042, 0, 2400, 9, 6, 20, 0]
  - [25, 10, 1.9422825637304266, 3.166847187822458, 0, 2500, 9, 6, 20, 0]
  - [26, 10, 2.3885139491031815, 3.0508985884375615, 0, 2600, 8, 6, 20, 0]
  - [27, 10, 2.0318522750270063, 3.1727334733086825, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 1.7588727579757069, 2.919842302260871, 0, 2800, 9, 6, 20, 0]
  - [29, 10, 1.966770689346402, 2.981227186230425, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.9318745950534228, 2.6831247565418628, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 2.088033351369805, 3.1395429627728384, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 1.9688835272020129, 3.085283613010722, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 1.4793844686802742, 2.69949325693473, 0, 3300, 10, 6, 20, 0]
  - [34, 10, 2.050407894287475, 3.023914453018596, 0, 3400, 9, 6, 20, 0]
  - [35, 10, 1.7346715787486686, 2.7066995410697277, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 1.9154337171139508, 2.8743572049980237, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.5286237346489917, 2.6924218385776695, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.6882310190768857, 2.4739080153092567, 0, 3800, 8, 6, 20, 0]
  - [39, 10, 1.8278190085574884, 2.628006091433433, 0, 3900, 6, 6, 20.01, 0.01]
  - [40, 10, 2.097633303236338, 2.8355979311797204, 0, 4000, 6, 6, 20, 0]
  - [41, 10, 1.6408976745507735, 2.435361347580168, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 1.9223436774451748, 2.8358871359985, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 1.700956064986883, 2.839212153207762, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 2.0338730330487076, 2.9188552006130064, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 1.9726903406828706, 2.888526752306218, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 2.1005593310974997, 3.212534898668882, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 2.354616962620121, 3.0384090331101565, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 2.3266247776426123, 3.328910801076895, 0, 4800, 9, 6, 20, 0]
  - [49, 10, 2.2172712591197703, 2.9921854950449718, 0, 4916, 9, 6, 20, 0]
  - [50, 10, 2.2346341522595434, 2.8704793929243384, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 2.04748146249415, 2.854178627344626, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 1.8920802499822695, 2.7468582420475527, 0, 5200, 8, 6, 20, 0]
  - [53, 10, 1.7310299872454165, 2.5243077463991814, 0, 5300, 12, 6, 20, 0]
  - [54, 10, 1.889935593798142, 2.851266962399963, 0, 5400, 13, 6, 20, 0]
  - [55, 10, 1.9043540767279734, 2.8121624711016837, 0, 5500, 14, 6, 20, 0]
  - [56, 10, 2.02231681839686, 2.795608830474943, 0, 5600, 12, 6, 20, 0]
  - [57, 10, 1.9297551704510507, 2.8788184590793975, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 2.3617728408193006, 3.2629868051890893, 0, 5800, 9, 6, 20, 0]
  - [59, 10, 2.0334153692821544, 3.1605248786619735, 0, 5900, 10, 6, 20, 0]
  - [60, 10, 1.9715947345097158, 2.95468317095073, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 2.091159469615242, 3.080744724293844, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 1.9393527699437751, 2.839813848399782, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 1.8980022323281198, 2.7321169539514765, 0, 6300, 9, 6, 20, 0]
  - [64, 10, 2.1803965967963768, 3.1576121901420886, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.298926883409074, 3.2204465620351534, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 2.392931273856073, 3.0822614213730386, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 2.047192835300793, 3.0935914149634494, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.5545349927415257, 3.3177231714226427, 0, 6800, 6, 6, 20, 0]
  - [69, 10, 1.6718587164730656, 3.0228202199682874, 0, 6900, 6, 6, 20, 0]
  - [70, 10, 2.1523675779907303, 2.9813737856086444, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 2.0357493167767955, 2.935931923769827, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 2.1230200177617524, 3.042674539846521, 0, 7200, 4, 6, 20, 0]
  - [73, 10, 1.5212687823500404, 2.5126055253963155, 0, 7300, 5, 6, 20, 0]
  - [74, 10, 1.6921133189513204, 2.864368647189146, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 1.6581892382113417, 2.4834584863540545, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.8453644789180321, 2.6285672638941384, 0, 7600, 9, 6, 20, 0]
  - [77, 10, 1.5312845716549612, 2.586367125613404, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 2.0826316908806293, 2.7545726691080845, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 1.6759191164546539, 2.9671186955999334, 0, 7961, 6, 6, 20, 0]
  - [80, 10, 1.937748941163066, 3.047119736730559, 0, 8000, 4, 6, 20, 0]
  - [81, 10, 2.02698651829749, 3.256443022036527, 0, 8100, 4, 6, 20, 0]
  - [82, 10, 2.494588463885313, 3.2510556363787115, 0, 8200, 5, 6, 20.01, 0.01]
  - [83, 10, 2.1448105116091942, 2.9035525601043672, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 1.8663796238146793, 3.003390108687138, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 1.8300671265850006, 3.0056967536126318, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 2.4626906246993783, 3.0050467132771606, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 2.2574163768487594, 3.165918676529125, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 1.842135826573002, 2.8614311500200613, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 1.7427431154819957, 2.862503132160474, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 2.3321482247810135, 3.324868130530524, 0, 9000, 10, 6, 20, 0]
  - [91, 10, 2.4093032907424616, 3.3223464101720253, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 2.1807925804689994, 3.200506852394638, 0, 9200, 9, 6, 20, 0]
  - [93, 10, 2.0534560764655114, 3.21496755401072, 0, 9300, 7, 6, 20, 0]
  - [94, 10, 2.298679574886422, 3.351681869263817, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 2.3333542144330823, 3.3457045451574503, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 2.311606064935241, 3.2753615934535985, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 2.4317164355582426, 3.367442786057448, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 2.4374292298372686, 3.278666308831337, 0, 9800, 9, 6, 20, 0]
  - [99, 10, 2.524825989420773, 3.4157111282463957, 0, 9900, 8, 6, 20, 0]
# checksum 052ad240c0b45998
