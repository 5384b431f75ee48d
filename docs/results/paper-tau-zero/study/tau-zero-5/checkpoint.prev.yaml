taugait_checkpoint: 1
generation: 99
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

rng: 12861871343679293266 8596894657369368561 17068576281697585778 604982139402452530 8976648908775264817 8663306100371750956 10985422665924872967 5512293239650279823 11144005255860219538 11709461311013285652 13274888425408633126 15037036153433042208 13025990879896842178 10188384112502904509 14271971617294847247 6326627841338450553 7391863279171150488 1028004966033491174 6808495941676298455 16701064197810539061 4578206001828784309 5584214830419873669 14473720684194668255 11603567778961601858 1717600106687204853 4707321697894723573 7618244114093777685 15814946168316532099 11588711029670716040 1978255021065464114 17391731203962587692 1157097709668503102 13572012453651640539 6891934048203768227 4547614270668381537 12432502429643757341 5523370839267636961 11389789087613323085 13612519819420744244 14216685671024772744 1294372206421264854 5031363317939637697 17538681930581694912 2720613879036942182 11466594229916431902 11954771322794755995 11514357039402885268 6157129672426828728 3616436126451550168 8122273233726203174 18082221232455928563 7662359740481112885 1415637961009203912 594678118868747619 5876453174679336567 13775443462445935433 2024058195828374270 6499685182557168000 3029615504730833382 3107279662818413843 9517542133411353178 10413400760610100591 14550041030500003514 5036871471797343360 3634498229865071264 13023161491753988823 8649955551655365924 7209418466678342762 9081335695072192021 16277361368417207634 2985204809776110089 3622839934413136938 16874133322881284609 18408048908950686702 14496830685451068344 17930432113191950527 3758951986135103281 3728003768859279757 5727674522436680174 10782919866231921230 13092154682864553885 3650321376049457001 2666585164639512298 17355840503135605321 10012847348672682861 2326397503063519790 15909069851084330703 7989941385229418385 624714984645994386 2879904287610307334 588843521890093711 12367085186182314942 15037233083545840523 2989414442805175962 13660787198510913970 6486380301869018118 9007902990947464590 18196213052351337997 13704329815293503564 14037234480380927138 3406463886487313557 9726497996826779840 2264110813642241696 1225664733074106804 7125402481480707985 5948544734027643976 3296092765575469731 2499318032454806834 10528324780183760679 7598799097247344600 16891622154582426819 18251050085103845132 13854896302911676033 15662368945322401679 8658265335916155703 16513820839815040666 11290820804320850212 17806087837749505747 13121383114217395445 8232745263073915109 5378910694468441661 3065524644412735663 18321534186280261023 5145713080991518096 15483878669579454212 10728018627064735426 1568759720124636533 4597709080058735196 2012753071203193049 15940840144311377136 12995834900272375915 6402337162232749213 11910644293356554965 14614679453417299741 511626301323333885 2860213563677889015 7208114138434360763 11265300118226996888 15966867158619692601 15391635310650167059 11883265220196437419 3662251595485727229 9034057048854167817 2820431507830461166 5262046097937124028 7910014674858276978 10894844694508848431 3694706968853511012 4862051503607915470 17603756284864780446 8653103310219085183 11891890517550507751 3176669111808040239 8606448829832467363 14666780228155553505 7873845555426028971 11955520809825000614 3212926444097569810 16737501176250641629 17244428088681054164 932324463747665033 17123746196953227230 8797556130791099351 11051560981701970311 13244064200580689628 9086800086781111502 3113263587302919280 4429352406666573121 2783043806498666553 7962576140695408861 6673648112601568160 8786368000338754240 7978722053009521649 3078842359255539992 1323226092432429016 2676389428681269664 6410069389892492040 12024111449262637503 11964190564346939115 11715148947357254775 10257821605590538940 11427131436480852010 10954290088544101819 3269797783360355461 11564685176322690781 11888748533114137625 16315327216295279972 2251064698920460815 8868191759227043327 13900986153133752005 18416444689764374341 2221378974108970573 1535670090282053295 10416652798498016326 14210666261941086138 16306935644445640782 10196558653384890391 18027928451261217953 8398370207457126615 404931085335481629 13087457462158835141 2676613100183537054 8919132299263656720 18347162459136939393 14749165932621967436 17635152149811724013 11260002952143009651 13517143938567960470 5271896888808434706 13453567555317736023 16465283977499372595 5359632047879338096 12246939731187588849 10204149443114805855 7899290872071962205 9649221811605242435 6461078751402503938 10529012250503853105 15863212574859789555 6098230257951361501 12658006526436010196 14258419991256668032 3526287346057262207 10626000540796873700 9876287683703759667 17785608951812834264 2773469717593408201 11438052837949828797 17584230745238409314 1612000070405864929 16747376915941124446 578381203938069941 2677750531473653039 15106966459973209090 1634147076248820155 6094006721878690417 1266596054507057659 9524600379327250617 3173504158234031284 11931979299191190159 15539993441536946546 8451952730223825027 5296936763348862259 6967010503658292264 6364646317650782681 4203709074597729440 13124476304134173242 2511663151522383050 3778350224077152675 4391478592358836595 12219979183609745700 17857733691005682379 13845515519609878993 10801729857831297885 15277266453132854343 13489045096249600659 4624731589223164736 11963858758801301761 12447642812106272760 10534842867935240947 695313594865603244 6299459843411255358 16168728748744115344 14199279011879368086 8471830899539186854 13697874813229376526 860014555842250766 4122218260103237344 2704703854119221580 5851323183203168984 6970378739200453155 13088937168549081471 3195632979200954982 14797066655817224789 7752267389103963132 14044006220218010110 17014414512821878537 17868045177404887973 11055124103117714577 10748481827719783277 12176091235486255945 17055397968013253480 7264693328002649621 4770769916777147576 1326133168943739693 2230551768602880671 11830906183792608554 360705792032215946 2729321295548374726 7022057573834864539 16485519123486120357 11623596294889219916 15292333623547028599 15034117963079177481 6314454320506679632 10328076622096041231 3091954659666074485 7252577509856595378 6146570756687222158 4222678060525873258 17593164397968603131 10920456906338092644 5369104455098079352 1944701475411084793 15640039926486952002 15511646604169736808 4194305297335483387 4353206972768457415 16075597358840261254 13287976847543844946 3795198669813400473 2281884515386723842 267
next_genome_id: 10000
next_species_id: 138
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 12, 26], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 5, 21], [10, 8, 23], [11, 7, 25], [12, 7, 27], [13, 6, 29]]
  splits: [[0, 7, 11], [2, 5, 9], [2, 6, 13], [2, 7, 12], [4, 8, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5703078495723741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.338423700016391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7714051860162683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8947441387269957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5968031543274585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8600214899063516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41693758653654617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3288917646312717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7699755761259552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6524369315469007, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9572606231991843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7209681134234447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9395667577121414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9439308141156619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7865747760585275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2405405535283363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5314890009809362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9421736785934371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5703078495723741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.319316047686398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9395667577121414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8153061867141977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2808754150520913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3904749681746034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8524326843901868, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9064575405361714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0214180585755157, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4106837924976459, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43626618875748024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45190880374396974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9395667577121414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46051626521081734, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4770346442946832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4407784981241427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6814110750161406, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38968424497205817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.050206539669666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9395667577121414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46051626521081734, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3326628660682447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9650354138380763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33801247751801355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.60026646902091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5703078495723741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06326704464149245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7307927905184375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.338423700016391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6619345345621097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5633462545061029, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5727603663242105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4789182454558294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8600214899063516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8924627567230722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41693758653654617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5532587821845412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6500843083871657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7209681134234447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9050485431568727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.997744362542312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6611558965130644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4407114086531077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29411905429162166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7286112362322847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33176214413965416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09326260121582192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9395667577121414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8178973038495252, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1471358923989343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39031598213611246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8153061867141977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.702937818689841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9185182277481994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4789182454558294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3904749681746034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38968424497205817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.319316047686398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6088399626048084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9572606231991843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7209681134234447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6775828515387617, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05080805355031626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6241104072536712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.185238280512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41693758653654617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5532587821845412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34841314168769966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9050485431568727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.31146356090930266, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5603174866263514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8586995154508734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38968424497205817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.319316047686398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.324344901937426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09326260121582192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9395667577121414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46051626521081734, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7352095311339353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.356789635443598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.074512115307295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37023438853005974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20328001216228708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20643858266884185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9146248029500545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6573803460095042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38968424497205817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3507395772545545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48146183953302296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.159518624301807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.338423700016391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46051626521081734, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5380915368042004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9414313042912978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5382995423687156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4789182454558294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8600214899063516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6291776111930859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08547686030104357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5532587821845412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.085241447415349, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7209681134234447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9050485431568727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.257912869112805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19725361911271522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.093781032213897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3904749681746034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38968424497205817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3245082338968137, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5532587821845412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9572606231991843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9395667577121414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4062506849223967, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3011738927740859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3013233383630105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9524237442715933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3553240126935455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9660127584956291, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3064468353219483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.338423700016391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.637856038623843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4789182454558294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8600214899063516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41693758653654617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9716761507280687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8561878517946024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9572606231991843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7209681134234447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9050485431568727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4293128058099734, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0918199690313426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2998743791059475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.256494340847972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6656144042771008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07014450700316155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0124942665856533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5951983722081955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04176981064385049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855051015076408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2985835874273021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.787032876831883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20868150412861386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.8024090552623964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1690391968155645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3515915571704213, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5552494823172054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4043784131294706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2913030251178688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8448522573432957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0380983873849243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6656144042771008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31920203488332594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8713831387064291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.060732894608128696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6769010146872574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3949022259168189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6623929699085584, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2998743791059475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.312896645547385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6726416323670771, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5088412114338045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11393783013750758, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.66297759001165, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.411516906552572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4817798637222164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5646286496877186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32497094760760553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01704389375954296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4052869724013801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6656144042771008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7747836536363613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7139479616654909, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.898119518862198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4698768904584901, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0124942665856533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5271176149144017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6552910539408388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.01942611990712506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855051015076408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6053317251242777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6656144042771008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.350585405247628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9726979536945015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.540158974191172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10474986429430144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.153122053496385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21870316135015472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7815050037795697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7547412218988562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9293526932720453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6769546461031384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6367977124377013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4627720446598693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5708780352576173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7603524278211733, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0124942665856533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.943821589948333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0034443711753153333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3528019124816302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9915052466692611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2998743791059475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1690391968155645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.055476169074373, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7928031893657231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3652362405427159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6853781834441004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44719847578310046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2193614957614494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3268381671844836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855051015076408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7587462482679064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2647011148414433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.907723375881001, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1690391968155645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38060453190238247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.581257905952905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.192688287685183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24294780114443493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4547799008743303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.339577958256045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2904585428555959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.753097994553968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5343318304641735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.367920013282222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9889210384892502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7767684930983941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4045012782287176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5659308914519865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01790118781654182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07234407028670575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260656441805609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9548402463091511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8237219274003373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.691639755243685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.9145273764242186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6367977124377013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0186334731212714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4589095146005073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08811227186987103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25591588271592025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2933671660939523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2370403043575653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.328568769421035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0124942665856533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.11204207714483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4516123725034837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6684887860396078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11023027543018843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.242298397404516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.018844567104265242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32074891852531273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2998743791059475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1690391968155645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6934219313430257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7699484774813238, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1415618154254153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0918199690313426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3648916643323235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3579683488095996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6562279772223563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2998743791059475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4834068030635448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0161781971416515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5459824217477505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7783842307667097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060313769493709896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5004383311559362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855051015076408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2985835874273021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.618282363214029, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9496055016664884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.408111873038974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.334232723399564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08313252074792107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3675290481831923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.73797273750316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7767684930983941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6229639159397622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07965940573514119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.435633215749085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6374198126986454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7547412218988562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2666277352369624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8598366023353166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6769546461031384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6367977124377013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13563693070008542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8357950499143643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5393154053568232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.138888550981926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.416782587606101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8760779064006281, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6773115688844227, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5062640341467382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2310773337186163, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8030842982357145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0989279679026347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5781764169099295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6915091134621987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18086607234727836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07916943187205872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28392663743043073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8800674327981035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7075769739866289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.226671390693769, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.3319150508334765, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6614894765968042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0999683367236817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0377469660849417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.764138017453613, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6229988177896684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.657055364317507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16457774611167642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6656144042771008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3333868123807, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.117559386317863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.566888783768562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25591588271592025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.557873030285908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7308059683375836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3382886065314517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6367977124377013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4515038161200682, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.541573604017077, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3254572690859032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5667846626757207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1136270487851834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1213253126474587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9843046929045698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02664922992110015, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.008400010693189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3703835294551867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4817702101992745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7767684930983941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2658821737836488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8357950499143643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4759487414736872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.915723250049761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14305502323488212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053023480672533874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2293209371342042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2980056607904937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6860829547564773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22936395497388568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6204129277203561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9581416639875338, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3907393962004697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4737161369841392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.120889702205124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30077423505796264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809568354440018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7194888396639778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6594457598737163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3981088191752311, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2467790681892343, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.496965915207513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6352290655810187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5813220087287836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.275238838158125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.157549435678356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22936395497388568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13981795910173678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5202046665045266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0496848220426138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3210779126095886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3368217174485061, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30145705843340675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7317329572184565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7362492008435102, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5055379563134825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8155620807553083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.915723250049761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2060680039179261, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.44158728487172, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14305502323488212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053023480672533874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.557221152651862, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2478611728870872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.504699400192253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7880967156885903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1789510729753765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49791527919755585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9432723235273952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34882637745825096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9988620042009415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6612734794280852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7314475441918615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6204129277203561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0970807381974488, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2507361340588567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4759487414736872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7536393808250732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.915723250049761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8739221008316791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14305502323488212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053023480672533874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8201892878176935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.544466365565507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.120889702205124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5117303865737526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29916865889965344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6204129277203561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29413527145823426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5723041337778028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5490783096435068, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7506728815585463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46019177368174985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.175219909034028, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4759487414736872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2980056607904937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.902382130234051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5772427877089892, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0382226184259119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3749760017353505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9877828835795746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.89199948132956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4109832711162934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0922506791032065, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.454725483671689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0061472371891187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.098260565250265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.915723250049761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2822356847940828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8635052553634819, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33279279613219476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2539313017548333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7506728815585463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3585592653722792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6204129277203561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9007411560963913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5685395951293075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5365506169538288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2980056607904937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.363601203212318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2029371830311586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6204129277203561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.686868736151095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5094476568381676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7589572105489157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.471061796860045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2980056607904937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.842817146723174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22936395497388568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0695420481485944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05374612564849224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2888098106599615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8850076438571908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053023480672533874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1478643756359315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8786092178505744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6834624292036366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0995827756960006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.915723250049761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7768370667772562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2822356847940828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6453641385771904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8635052553634819, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.100159163197319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33279279613219476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2845279956701839, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6237350251938805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053023480672533874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46019177368174985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1271599965363013, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3907393962004697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4759487414736872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4952474907311015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1814383845902805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.915723250049761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8933596900022422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.100159163197319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6222406731735581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5277803006503984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5733973176956351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46019177368174985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.175219909034028, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2980056607904937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22936395497388568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043538550357071215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6204129277203561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5858662130711707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28472435146051817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10650938832630996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5117138514197306, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.110678427601286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5775319564970065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2980056607904937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7362298039829787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22936395497388568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5957944044298877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32123171073556767, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3907393962004697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0339337999295366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.120889702205124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0995827756960006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7289771440130903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.915723250049761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7768370667772562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2822356847940828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8635052553634819, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.100159163197319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33279279613219476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6210074637132903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7506728815585463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053023480672533874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46019177368174985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.175219909034028, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8491951271558597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9671567346531754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8685632354451245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6626979193451227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9779855303671208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1981127778546243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13093106441916502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.408985435448653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04779932657048283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5496609388868104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2977642059490813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4502977938578416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2096529957179674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.908793871652161, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2501173229755032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35750034797079755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.7795864338939715, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.778124487182383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6961290428177069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6626979193451227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.731394137278191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13093106441916502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9512034008407555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.408985435448653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04779932657048283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.399639584204507, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.862098861910122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4502977938578416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7921988690292694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30408793477383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8485705509188184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49053453298985694, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0630665772048, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.778124487182383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2784356845971505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6626979193451227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30276198616053707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13093106441916502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3443939386450476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04779932657048283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7121810935364301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2303600152061627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0818667378139937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8927750650938542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35750034797079755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.778124487182383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8426955698063628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8685632354451245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6626979193451227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22122597017532342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.029115109767860803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0017978142375920936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.408985435448653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04779932657048283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6597769654022836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2303600152061627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4502977938578416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09434972929789531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.4590809047407416, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.778124487182383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8685632354451245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6626979193451227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9970892872584276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30076350108062544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2702240572658507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13093106441916502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.408985435448653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04779932657048283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6597769654022836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.960205359681845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4502977938578416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7238802414119361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32520424445126284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8685632354451245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07457615902605752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30076350108062544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0915180258358538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.408985435448653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3216292034366608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6597769654022836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.176863885349661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4502977938578416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8497628659631757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3220211502030006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6073390721116245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5863197591818414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4159649045046745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6450534233574086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.763658571220948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12442452559833506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5126614034844816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3335492423640133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4803474664743949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8327461046017617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9699151547486677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2778266400815492, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5554789384607799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08268431571628326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6570372211064943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5868348902540548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7561378385564161, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7571517962671983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5383302549393103, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.547290906800027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7021466089145083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22928788675963752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4162060919691817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3295398129884749, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.669387164652547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03382977864575998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.901764392262308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.71295838636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2855584033188618, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.174265960704473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.421368925568266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33874046427473214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9638116822761595, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7519568876321796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.845494796425699, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.300329902560402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7987740126096574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22651657003498052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5399158982741601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32710354847664475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3807910582029659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12450273717688154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.901764392262308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.710973242957644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9425095829711303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9959385682548181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2763346251489449, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2068415884646284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49307913198861725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49276939522983654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.456117966043858, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22867129081350934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7021466089145083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.017740426346258775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5399158982741601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3295398129884749, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.669387164652547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03382977864575998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.901764392262308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.125368099471542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2855584033188618, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.174265960704473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3798496792752484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2748024689088972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49307913198861725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49276939522983654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.456117966043858, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.300329902560402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7021466089145083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22928788675963752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5399158982741601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3495429829959767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.669387164652547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25185017108230406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.901764392262308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.71295838636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7549617476362932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.174265960704473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.421368925568266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33874046427473214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49307913198861725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.029306114355363122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.456117966043858, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.300329902560402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7021466089145083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22928788675963752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.04245559213324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5399158982741601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3295398129884749, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.669387164652547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8756525647075472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03382977864575998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.901764392262308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.766650448035176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5349200735644621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4853414411301341, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.421368925568266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5369981506450238, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5777485102840354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49276939522983654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.456117966043858, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.300329902560402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.714775889851506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22928788675963752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5399158982741601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.836699325802127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8228311133274437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24851036076853172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.901764392262308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.32716862789301, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2855584033188618, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46386282068087226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02460929913583021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33874046427473214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49307913198861725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49276939522983654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.678007891737437, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6407634946520036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3826163725143843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.705768974738274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10916148912094426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30394660861759615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1560045327627393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8864378202550015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5638952770928767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9382453159445814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.071210485857395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09333337872435488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2983883513740608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04482977463434924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.864179528857128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.286107933984877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.033597384320437684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1656565974187414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4117868971888785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.102476416523517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.855151091007913, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6407634946520036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7455855284544728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.705768974738274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10916148912094426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6245841307582751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3404482602232661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6492042547207773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08183465865620532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4826860566240883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1279805722147387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09333337872435488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0319715940390157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12419470825586543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.864179528857128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.501961842524716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4809545941929295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030974174393200382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4829283125507673, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9371793997384615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.819254538932664, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30012545298983473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3826163725143843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.705768974738274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10916148912094426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9215013681770505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1560045327627393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5699743509648538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5638952770928767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4826860566240883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9949087140237585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0047969966684644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2983883513740608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9168982537051042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.864179528857128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.168477902223782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5063028381622938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1656565974187414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3434623280819711, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9371793997384615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.274599360678886, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6407634946520036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.268016622854244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.705768974738274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5237153871835551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9215013681770505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1560045327627393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8864378202550015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5638952770928767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4826860566240883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.279222344008743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09333337872435488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2983883513740608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12419470825586543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.864179528857128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.168477902223782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5063028381622938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1656565974187414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.734791460150224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9371793997384615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.855151091007913, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9487444321165575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0605781426866976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4234222270113763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3481092713799672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4272188391036313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41489159306131745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3964011855231313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9487444321165575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013118121090324064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2666489719731393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9227352050248032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12852642436150385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7046393264684347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3630829624976706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9487444321165575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.746572985348773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0294321113337923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1066090450047512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9493859436052734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6210405557594959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5238054779971655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.133208481156948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5955533010793539, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.873744234159065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48825377966415917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0648322537565462, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7332871829609493, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.784837405478396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.910141233701762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3699231573708448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5976681872033629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6335401160878746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.847202987214618, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5645195448848634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9487444321165575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.320843471206073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0117601197894517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1779465872682493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.5720424245891786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2991484880436994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9461989614463561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9487444321165575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6786019963069687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6662648527310846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.022255659181862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44257978834390177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1690391968155645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1530867086800212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9230559924900936, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6786019963069687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0225285977338743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2296108459945676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0391831393163966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.438603288989948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1690391968155645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8868270149386281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9461989614463561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1628647043544453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8954474118432756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02180671061380668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8524183035419566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.09173612937779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2906102896908528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.763644896497274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5001311554229, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11984550187939158, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1228087941436506, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.712309408837302, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3507960964964423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4330888150283148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1459495430036255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37671265621846245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7106662973320077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.002944929649163819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6120561229223778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8602641915664542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8305836401365025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.473041805458388, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37152154820627425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9487444321165575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.156641573874773, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4938922848843554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10571767139874022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0345222257995181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8020846689473407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7839407161616735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.595266465465095, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6105726628314505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.080750343779694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.251303548575839, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.897372602119027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05835869794736315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24743541452030265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6051904770121057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4305632588678099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9487444321165575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7598197515186236, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8074308611304216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.614003889790963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8172309956701292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1189155152208152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4956616454155904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5031097672995897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1690391968155645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9461989614463561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.431404648115527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.3830361238183, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41416847013481656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07767492945083898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.840001056268306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.570183863423294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32942707472945254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07062156191177493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3353106045747194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1942227647337023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05561994948593618, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6786019963069687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6662648527310846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9834155131293434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.586064437147505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.587998764985242, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49539155258998624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44257978834390177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.3831176370674023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.048521064933782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9461989614463561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7207162965733491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1742793492857433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6662648527310846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2383342307842654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.015076425166848928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1690391968155645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6342089890307527, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8911852945785352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21504505952472508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8590907815164572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0419353231119537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9758152821873116, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5476352921067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0095230979243697, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9487444321165575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9321732353607777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6786019963069687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6662648527310846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0461677133804246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.021366359188268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9579632079259619, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1690391968155645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5915257224265222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6635037908578321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9385576053545467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5483696412445067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6786019963069687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7870559285637193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6662648527310846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8796230058027317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44257978834390177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.925669968978929, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9461989614463561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
species:
  - id: 7
    best_fitness: 10
    last_improved: 14
    created: 1
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915]
    representative:
      id: 9808
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7253115582357692, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8051293990140818, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.04490814553446362, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.343871100671798, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9503147447511358, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.28410655211210517, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.06593698879542997, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2425866363274796, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5703078495723741, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.4176439146494735, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.045411282161820665, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.11627417481512198, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.1644006694821964, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6491064891318084, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4242341174923112, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.338423700016391, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2554008083756845, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 83
    created: 82
    members: [9975, 9976, 9977, 9978]
    representative:
      id: 9826
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.511288897216537, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.3826163725143843, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.705768974738274, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.10916148912094426, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.904821539831787, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1560045327627393, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2713744921355511, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9965363066951485, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.4826860566240883, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1279805722147387, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.46260041081147185, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2983883513740608, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.3092177446772144, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.135010074996042, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3604199443264973, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5434043621310156, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2838927306194994, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3132188208956894, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9371793997384615, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.855151091007913, enabled: true}
  - id: 119
    best_fitness: 10
    last_improved: 88
    created: 87
    members: [9917, 9919, 9921, 9922, 9923, 9924, 9926, 9928, 9930, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942]
    representative:
      id: 9857
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.25591588271592025, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7547412218988562, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.6769546461031384, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6367977124377013, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7767684930983941, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8357950499143643, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 123
    best_fitness: 10
    last_improved: 97
    created: 91
    members: [9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9968]
    representative:
      id: 9850
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4759487414736872, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5384723709206902, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0206804529879687, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5788322820441301, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.14305502323488212, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.37314290613812157, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4413888651452642, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 128
    best_fitness: 8.330499455841995
    last_improved: 93
    created: 93
    members: [9932, 9962, 9963, 9964, 9965, 9966, 9967]
    representative:
      id: 9873
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.778124487182383, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8685632354451245, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6626979193451227, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.30076350108062544, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.13093106441916502, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.408985435448653, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.04779932657048283, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6597769654022836, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.2303600152061627, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.4502977938578416, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.35750034797079755, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 133
    best_fitness: 2.5375690288497754
    last_improved: 97
    created: 96
    members: [9920, 9969, 9970, 9971, 9972, 9973, 9974]
    representative:
      id: 9897
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.540916048549377, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2289602541823563, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5044771408008097, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5287488910690421, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3295398129884749, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3119747812838378, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.33359347126641836, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.0649155521303553, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.7992463812451267, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0181942997389388, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6848012384167665, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.421368925568266, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.33874046427473214, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2084742035003216, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.24578107720662157, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.456117966043858, enabled: true}
  - id: 135
    best_fitness: 9.24250203250172
    last_improved: 98
    created: 98
    members: [9916, 9918, 9925, 9927, 9931, 9933, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9836
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.587995504703499, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.049019615637228675, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.09348717022261521, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.15609243418505947, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1776190834189766, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8233809791773536, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.8356433918385098, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.616125990547993, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.073986781271368, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.605222955999029, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.631040526950661, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 136
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9929]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 137
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9994]
    representative:
      id: 9994
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.41416847013481656, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.07767492945083898, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.840001056268306, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.570183863423294, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.32942707472945254, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.07062156191177493, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.3353106045747194, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1942227647337023, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.05561994948593618, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 227
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0358764767338835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.661100170061602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24010747483407768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07048704511642884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47218291879243324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.657595169549868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4241677959530843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47414085190131655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25173080105335727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6284131223972625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1814491935259257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7371079586738897, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8607865888910349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5837169495323407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8698377256350054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9936354271762882, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6779988254753382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04382331378122087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.680280601520378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8759962200221936, enabled: true}
history:
  - [0, 8.190988747508385, 0.08675440610488551, 0.8159311096624072, 0, 87, 4, 6, 20, 0]
  - [1, 8.190988747508385, 0.1831414941266982, 0.8792938789908725, 0, 100, 8, 6, 20, 0]
  - [2, 10, 0.41662776696318815, 1.3922555342970213, 0, 227, 7, 6, 20, 0]
  - [3, 10, 1.4332192947426043, 2.9515024062735606, 0, 320, 5, 6, 20, 0]
  - [4, 10, 1.7619841254692201, 2.7774366121487235, 0, 427, 6, 6, 20, 0]
  - [5, 10, 1.546416060702374, 2.8028657839843456, 0, 500, 5, 6, 20, 0]
  - [6, 10, 2.2704459935420034, 2.828701022192753, 0, 622, 5, 6, 20, 0]
  - [7, 10, 2.559925712859475, 3.2877571806128842, 0, 720, 6, 6, 20, 0]
  - [8, 10, 2.448935026601156, 3.192542802277682, 0, 802, 6, 6, 20, 0]
  - [9, 10, 2.7936435986666823, 3.596396167134478, 0, 900, 6, 6, 20, 0]
  - [10, 10, 2.7356679392624392, 3.591289753555691, 0, 1000, 5, 6, 20, 0]
  - [11, 10, 2.6044552503762217, 3.512864994245933, 0, 1100, 6, 6, 20, 0]
  - [12, 10, 2.455622516581441, 3.343181079146078, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 2.6874577016113728, 3.322885188242225, 0, 1300, 7, 6, 20.01, 0.01]
  - [14, 10, 2.495591146983872, 3.117553147038906, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 2.604296118377154, 3.4435258860172016, 0, 1500, 9, 6, 20, 0]
  - [16, 10, 2.3088947192984315, 3.545181995242423, 0, 1600, 10, 6, 20, 0]
  - [17, 10, 3.5139283651097886, 4.217354773773498, 0, 1700, 9, 6, 20.01, 0.01]
  - [18, 10, 3.5838675600481413, 4.008961195465603, 0, 1816, 9, 6, 20, 0]
  - [19, 10, 3.0169701545645347, 3.568679189609922, 0, 1920, 9, 6, 20, 0]
  - [20, 10, 2.917022147819623, 3.224485237155197, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 2.712442348791452, 3.3835837714147075, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 3.023442599677975, 3.395539293070719, 0, 2200, 5, 6, 20, 0]
  - [23, 10, 2.8019936961855034, 3.3629810086059124, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 3.6957687502722028, 3.561466346267538, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 3.0760725592688867, 3.530295384347107, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 3.535397998176124, 3.456733571634232, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 3.5649769478215267, 3.658326051568625, 0, 2700, 7, 6, 20, 0]
  - [28, 10, 2.985453898530679, 3.501909458794369, 0, 2800, 8, 6, 20, 0]
  - [29, 10, 4.456774142735222, 4.084431124821792, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 4.1616546275589315, 3.995802732099397, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 3.8004297221806316, 3.7666629324047083, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 3.934642877242391, 3.8074987773992843, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 3.7034777840457336, 3.8816237860102287, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 3.098436724160398, 3.401142451720212, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 3.9127116196651195, 3.648877271306346, 0, 3500, 4, 6, 20, 0]
  - [36, 10, 3.1516276188524923, 3.3892437612515534, 0, 3600, 4, 6, 20, 0]
  - [37, 10, 3.8169440238956986, 3.6919240684458323, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 3.1645237888091975, 3.7807626977364954, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 3.2151436463400493, 3.786868380120835, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 3.061375976965586, 3.5078985054125713, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 3.429741668174202, 3.596278861709799, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 3.102645531895837, 3.477083556108651, 0, 4200, 13, 6, 20, 0]
  - [43, 10, 3.7388651619786373, 3.8308820022322267, 0, 4300, 15, 6, 20, 0]
  - [44, 10, 3.4425786887798675, 3.6148912032180114, 0, 4400, 15, 6, 20, 0]
  - [45, 10, 3.9508227290033138, 3.8146803472012842, 0, 4500, 13, 6, 20, 0]
  - [46, 10, 3.7448284185592446, 3.7355260594617268, 0, 4600, 13, 6, 20, 0]
  - [47, 10, 4.149470309733572, 3.9810830429904995, 0, 4700, 15, 6, 20, 0]
  - [48, 10, 3.164113148196137, 3.6593213065629238, 0, 4800, 15, 6, 20.01, 0.01]
  - [49, 10, 3.6671485049349384, 3.906446061563386, 0, 4900, 13, 6, 20, 0]
  - [50, 10, 3.6311890394660544, 3.997167388313836, 0, 5000, 11, 6, 20, 0]
  - [51, 10, 3.453500683602976, 3.8752371387257383, 0, 5100, 12, 6, 20, 0]
  - [52, 10, 4.351708653897067, 4.090263684377154, 0, 5200, 13, 6, 20, 0]
  - [53, 10, 4.0480586809412555, 4.020854920210092, 0, 5300, 11, 6, 20, 0]
  - [54, 10, 3.4259270584719332, 3.8270260521697383, 0, 5400, 13, 6, 20, 0]
  - [55, 10, 3.8729565957139225, 3.8931315014597985, 0, 5500, 11, 6, 20, 0]
  - [56, 10, 4.159852191016247, 3.8790298882672882, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 3.652688523664507, 3.9023819538300937, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 3.276797656736809, 3.6403447670931737, 0, 5800, 10, 6, 20, 0]
  - [59, 10, 3.819408698962877, 3.8377825745654706, 0, 5900, 9, 6, 20, 0]
  - [60, 10, 3.677429473774798, 3.837263075106581, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 3.6415101334443643, 3.8470524900475285, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 4.181054371842418, 4.095559255946921, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 3.6664353835531363, 3.7607008217730016, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 3.8324437388213664, 3.8535681060820606, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 3.719926913830302, 3.870197851537358, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 4.022022810982974, 3.948221425217141, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 3.9205493538383562, 4.058876329536928, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 3.663475911461964, 3.864584489324537, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.829019257976751, 3.1309377436615167, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 3.0593082774056315, 3.6139156248012325, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 3.358494266167398, 3.6661808656420476, 0, 7100, 12, 6, 20, 0]
  - [72, 10, 3.66823665798442, 3.756377352294957, 0, 7200, 12, 6, 20.01, 0.01]
  - [73, 10, 3.136554556782152, 3.3783654805490015, 0, 7300, 13, 6, 20, 0]
  - [74, 10, 2.9421077479910434, 3.598463241570533, 0, 7400, 11, 6, 20.01, 0.01]
  - [75, 10, 3.2321317236916127, 3.6847038878665574, 0, 7500, 12, 6, 20, 0]
  - [76, 10, 3.913643034570608, 3.642976843110471, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 2.9804464536989337, 3.6335163807830675, 0, 7700, 13, 6, 20, 0]
  - [78, 10, 3.6153849155285993, 3.957034099444588, 0, 7800, 13, 6, 20, 0]
  - [79, 10, 3.382671245836913, 3.7635970875248503, 0, 7900, 15, 6, 20, 0]
  - [80, 10, 3.382204079061527, 3.76554262208572, 0, 8000, 14, 6, 20, 0]
  - [81, 10, 3.0096962953471764, 3.6576667911832863, 0, 8100, 13, 6, 20, 0]
  - [82, 10, 3.277761449747422, 3.674350464530216, 0, 8200, 13, 6, 20, 0]
  - [83, 10, 3.768619750948263, 3.925537218492139, 0, 8315, 13, 6, 20, 0]
  - [84, 10, 3.1418212700513406, 3.6598316378303704, 0, 8411, 11, 6, 20, 0]
  - [85, 10, 3.8278014055692178, 4.002192238473155, 0, 8500, 13, 6, 20.01, 0.01]
  - [86, 10, 3.496628824943684, 3.6889003966903693, 0, 8600, 12, 6, 20.01, 0.02]
  - [87, 10, 3.6959311414408176, 3.6547031280262883, 0, 8700, 10, 6, 19.96, 0]
  - [88, 10, 2.929956399885071, 3.5673707896486637, 0, 8800, 11, 6, 19.92, 0]
  - [89, 10, 3.70013981712673, 3.691667496438358, 0, 8900, 9, 6, 19.91, 0]
  - [90, 10, 3.4354219640305894, 3.601367811816046, 0, 9000, 6, 6, 19.87, 0]
  - [91, 10, 4.12490647521511, 3.5296243399120497, 0, 9100, 7, 6, 19.9, 0]
  - [92, 10, 3.5255181148633192, 3.6965842337386676, 0, 9200, 7, 6, 19.95, 0]
  - [93, 10, 4.176199773782773, 3.7091846021851107, 0, 9300, 11, 6, 19.94, 0]
  - [94, 10, 3.7229599431809377, 3.83623564535979, 0, 9400, 8, 6, 19.73, 0]
  - [95, 10, 3.547138113904795, 3.660768838948457, 0, 9500, 9, 6, 19.9, 0]
  - [96, 10, 3.084172242150298, 3.6339317561320694, 0, 9600, 10, 6, 19.93, 0]
  - [97, 10, 4.004255651958992, 3.8271999358339013, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 3.8812287488122554, 3.9605620872270304, 0, 9800, 10, 6, 20, 0]
# checksum fnv1a64 958ee897ab3d72ef
