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
  target_species: 5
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

rng: 12726383527929654575 2361244000832721899 1059944998951422445 5852054090388975233 8054737986744929919 6167946901876927241 13690458720555946458 16446669759206037748 17341826318814529425 9144496082057320612 5471415996873531206 3841492898173170507 14366435762021170108 1626481203034915092 18004705657179748292 15530123560566400112 13887577398923284525 3052074076844529207 11496275656887330111 6492468405339264974 13994431910755926636 17078641302642407609 9749347015634748678 6958926630365146991 9955559113021587305 10471190203336230255 3121373805044437646 11364573079977100603 7824263509360100919 3443287759273866161 17120339295390714795 16410739429639807206 7308297994914786195 15161933186108327772 15731921269587177221 16783340499783960019 6298313534309402850 17886605863991178013 3179596697771943893 7208143264707324942 16397755014744256062 16457027609709224605 8327022621665026493 15771623529919236176 3323903437252415224 8174722211566378450 16767140644990072452 8051262922953644220 12069230542491842048 16293873069569708757 15521381984293805759 13137547681269569524 1203066836361734353 17934575390461709592 8319142712043246467 4176179532870471190 16010402196297567327 4546327208721629634 426396646785625650 9007709778356956288 5320744088051379543 3029861059490618816 12655309111474917060 6471785873493373870 8858062303070434968 18279327119634773079 11576889646711106590 1362172403514360226 8226324022734351058 15766261092893676532 14405778662178555083 1545439621546002726 9504399394336196237 17636252912351242806 13636342604229794343 5886511999522276674 16708865213127656642 3763961650550291544 14703206731376521975 17656408324500922318 8207915047260248206 12870809509053412038 10124493892953677070 2338255878053763184 7008870209081101884 4658074777795800501 11481858909197233357 18239538672671532586 16726786871875297295 6364733574656520951 14830355491046485652 4905572808015132908 1676961766202351025 2479943758388421679 13229047175779757500 6961597165002072527 3439877663566124480 14182508910027108273 12735691055494359101 3586492549787913590 12179273764935842291 15167915518286654597 5789015766975233901 12059619512604698206 8410338007762888705 9683632521450194371 17548719939614352299 18371239744731889769 2537825637385184757 12416325086602437186 5549547699821710093 18267408374342197209 3570082509921694664 3498867524212181059 633154046147797784 17214711396623915415 5182918902109561231 18261199761652775467 8665599575215976689 15944820381487657824 7496472266211032261 11212568749128878499 18086017112370428019 16362159029852255844 1827974990138032193 11601885799684717674 10420251223579198561 11227608456067140893 14678344310578988590 14783988338101790170 5424979042793641959 7339864513117346270 2966499737484504162 14330466882347088225 15103694750325267401 7857931459935075704 7240977899268611064 11310362379877042654 13810263598835520289 18392100356334981668 11329554083199497692 13480586134805220976 7998810903722264403 16290916476285396575 14024920327952131154 2200052678380819555 2213841680448239543 9231634192228910967 10002915370066893269 13226289500503863141 17908460224567767588 8056669777887533333 1688481301570749063 11602922141839647374 458199683500839606 3899110789316896641 7999163912613419309 5879760973555540426 16634092784502381301 2252187125936888072 2623447737636083322 13998758556905818672 3969272068123779816 659684353906756294 2674321695556605790 6010597640522992341 16046750253330715520 16750265392020824953 10859773748951227469 16953322901826632500 494277901405917252 4132407647704012273 15299378360312472841 9001964207935214488 16088177587497798847 2810104521582182212 17522148089058145547 13527041918208634200 17683537124398973580 14565049138678118178 8520834363540610197 15514913219409580438 336964249171767639 7318652420287668738 13181412906013771751 15270720000914854285 15225823795464018060 681891171578202631 18191748005839720018 5204272547411005737 3276458919799613502 9434255615190409349 8740578115853585252 7962888694633488774 16529383646317307793 7870447729267944324 13755348029337395531 14303752909898026591 11990637859166970848 8585927428623147876 17382669401598848040 3374859781450501926 4407814490368279548 9756237107708042902 17249880826379747958 16864126687532747436 8510545626262837341 486581959886924954 4495295455606079312 5932013036803528134 2058560243559220265 16833044723833813729 12725015391729074883 9278327593688689487 15180818672760108075 2638901594391648768 4474256321730519986 10830343479624786924 14526899987498372052 12001933260236776414 10626289647234901070 15224288276865540152 8358935449985618466 6982167123474241093 663902327844265086 12882826299952958996 17176669976410385082 17748288378746901952 3564804915142209681 50010279316771414 12532711930405836732 6074758861878656761 3863545973195353211 5820228777214448347 1835635943927574711 5075466236467063758 6673357906593068361 8240106247713230022 12674547616907187813 2778512078510143232 8811575933495497192 9623521934781175534 13464023826002052973 3393129433748823931 4529600103896692674 6029010501798933332 232896832404709567 3464451376889185218 15110370503154393091 2789372241965518356 6697547551317858998 6935137461805122855 2760648199872335421 11475476311645537707 6813115439693535470 14803693671034377963 16297667277101266292 12135134281601058942 14359197640164048053 15855933449348518775 3986909597794802568 1946541477910124653 13156176656516438540 15979133756412987200 12464976019910152365 1894125568029792620 16561773707621341203 13054385170872316914 15337535223215616835 15861237563075274755 964058747004098005 17091066175550577007 6037860306120320920 10876342920354305400 15727811824896338755 314580566601907149 15026499524598201461 5920294171613171631 13258983656845047373 6655028094156322615 11509636639273683352 2260757203655905303 16325894892781629829 5113848766960190700 3247985120772336604 470050858296240931 15668736532963036163 2958105989827606133 7817889722072582405 11869140479036219355 12049130286851938864 3818180511411771239 6197400935937600020 12049090278596555764 3687450709246558359 17621619623824764369 7051254962712763544 17935086253531122932 5425700653673310621 16428108119450271349 11407276700848984826 7274449846355723781 14329269312434199602 1092616567014552081 3595483307382619545 7789354868132057688 12964768167676411452 16452744746594730538 4037810049148964999 66529643678976859 1436238069940782155 17660348500142385407 224
next_genome_id: 10100
next_species_id: 102
threshold: 8.700000000000001
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 11, 24], [1, 14, 30], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 15, 32], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [4, 16, 34], [9, 5, 21], [10, 7, 23], [11, 5, 25], [12, 6, 27], [13, 6, 29], [14, 8, 31], [15, 6, 33], [16, 8, 35]]
  splits: [[0, 6, 13], [1, 5, 11], [1, 7, 10], [1, 8, 14], [2, 5, 9], [3, 6, 15], [4, 6, 12], [4, 8, 16]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.351764516398426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4348772520579325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22456065450788099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1069548593474139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03379491660266459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725661264731525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6684419301026057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.596447887000846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5749433839843563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7954337559612057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8862612239046914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.99865270296439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.667028964949343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8495997059516508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6074191472918373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.302848734983451, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.527942642419289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009771899817320295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.437892154450833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14862793875564678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8020476928144058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17310148384113577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41263167653892047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6684419301026057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.997631754557942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5986021005134438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8114010619177509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.540821319256985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3397844940042387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8972511678498492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5430284267417984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27439674991427077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6962364822438583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7691402173986057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.009775555605942, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8938298399177447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4642092392852817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0269838539938039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14862793875564678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2984559160888227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17310148384113577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41263167653892047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6684419301026057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.997631754557942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7954337559612057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4797792344408944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3397844940042387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8972511678498492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5430284267417984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23896997743570705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6962364822438583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7691402173986057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.009775555605942, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7018370497985027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8163946166430498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4538766486964463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.770282386128699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03379491660266459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725661264731525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.375591455517015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.40194228084131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3141627618530464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0248247818878249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8862612239046914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.99865270296439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5741053337525481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6074191472918373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9893766324471212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.914986559584468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7166682654850156, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3588788708325037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7018370497985027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.09585978657831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4538766486964463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1069548593474139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.273596976988635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3556190839929301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.375591455517015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.851656327356501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3141627618530464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0248247818878249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8862612239046914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5291286181692332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5741053337525481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25054765628634473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1406026089160761, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6848157946182216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.914986559584468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7166682654850156, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8938298399177447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4642092392852817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4348772520579325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07218128949890626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2984559160888227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03379491660266459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.289961321589732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6684419301026057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.228204577466667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.004223323340260321, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7954337559612057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.139540495140389, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.99865270296439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.667028964949343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5430284267417984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23896997743570705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14377025071442412, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.035276946508684515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3969400656740303, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36909606190500605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.351764516398426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4348772520579325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22456065450788099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1069548593474139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03379491660266459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725661264731525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.001067963660633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.596447887000846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5749433839843563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2730282476998787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8862612239046914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19707976202705035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.667028964949343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2340020478151432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6074191472918373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7512831693730766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4940690821929401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4642092392852817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1571136718714712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33728932043059345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2984559160888227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05030252785739299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41263167653892047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6684419301026057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.997631754557942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7954337559612057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4797792344408944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3397844940042387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8972511678498492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5430284267417984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23896997743570705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47142119208828176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6098817777201349, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.009775555605942, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3769117552888694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.914151554744264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4348772520579325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5240150999049258, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2984559160888227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.010293557035144174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0550956021160372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6684419301026057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.997631754557942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5749433839843563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7954337559612057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.909936822436692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.437855217331898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8972511678498492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8495997059516508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23896997743570705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1620696966935258, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6962364822438583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1384362878178762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3588788708325037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4642092392852817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0269838539938039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4538766486964463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2488064725171963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6888841357502526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09915457009661582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1944695876673346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.997631754557942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9650819809814477, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8862612239046914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0685495049388523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.859161084898897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25054765628634473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1406026089160761, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9155720527728931, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865043215948317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.009775555605942, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8938298399177447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4642092392852817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0269838539938039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14862793875564678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2984559160888227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17310148384113577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41263167653892047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4115701653608148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.602723792732804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7954337559612057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4797792344408944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3397844940042387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8972511678498492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4220026206110417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23896997743570705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6962364822438583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7691402173986057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.009775555605942, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3588788708325037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7018370497985027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4348772520579325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4538766486964463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1069548593474139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03379491660266459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22468888015671779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.960242971618491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.40194228084131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5749433839843563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6524920883500942, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8862612239046914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3431146641836147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.667028964949343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9555048689841854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9236783907141641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.302848734983451, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8938298399177447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4642092392852817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0269838539938039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4900010971395194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2984559160888227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17310148384113577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41263167653892047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6684419301026057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.997631754557942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.396690395866309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06328798268775626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4797792344408944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6920890245539206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8972511678498492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5430284267417984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23896997743570705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8687924386624903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7691402173986057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.16513646381131, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3588788708325037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4642092392852817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5097094587184536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35085818843982475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2984559160888227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.273596976988635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.042732851388462834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1334313507988814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.997631754557942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0248247818878249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4797792344408944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.99865270296439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8972511678498492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5430284267417984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1406026089160761, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8769519406945384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7691402173986057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0749656270120593, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.229989262516375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4348772520579325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22456065450788099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7937737207353535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03379491660266459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5725661264731525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6684419301026057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.411828381337308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2279926136865877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.605040336667524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8862612239046914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.99865270296439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.667028964949343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.030573089769929895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6074191472918373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.642256150966481, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06228674855780558, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8938298399177447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7936534712056071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.77454053579017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14862793875564678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6873896596924586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17310148384113577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41263167653892047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.904719077463669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.997631754557942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7954337559612057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4797792344408944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3397844940042387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8972511678498492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5430284267417984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23896997743570705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6962364822438583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7691402173986057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2639487023602407, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2520029027479096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48332856280556247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03594600415459248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.58587480466485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08410350355930438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09915457009661582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.435457163096743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.596447887000846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5749433839843563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7954337559612057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8862612239046914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.998560226477788, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5741053337525481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25054765628634473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.867584525002604, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4910050385674096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.302848734983451, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5526235563502517, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5453340463277985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4642092392852817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0269838539938039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14862793875564678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2984559160888227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5859825266017281, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41263167653892047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6684419301026057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.997631754557942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15090515970654517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7954337559612057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4797792344408944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.765699648669799, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8972511678498492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.746265890335184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23896997743570705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6962364822438583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27824337303524294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.009775555605942, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9739356694785136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03543060206786569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.656134397757318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17508895237121602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6974943019382855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8171168244403408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3768394247271896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7389046842719118, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04630805723243586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.052987459997909, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0788973065756142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2162363922539212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1871420502441064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12194328913812286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.343276186390271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41219204931521425, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.040974643179762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9305761147218716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7636807332918705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14737971392471194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8171168244403408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6123672615982169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4894312102187306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.853866100702993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5760164693980386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6184887801876933, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3973555683670733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5306180397767912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3250668356155628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.0851803571065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3950473493402038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8302364144552526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7707263417531335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2023732353008416, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8066712026529768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9526409413105281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.012587333463026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08947553624032534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3440067683801929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418210791727449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5198747699065709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6967064682456672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8072095145798717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011520034781786426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2281951937539473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22014687112339384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3973555683670733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6547059380364824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7289885322780355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0512026695269432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1871420502441064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47277699745641555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14501760614479287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.323436873949431, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8299139334429249, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1217881145837747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.656134397757318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9873370077975399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05639596625776666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37273546664976553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.288148085636286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.72780315947681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.009952423131619363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47692142761730394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7840671287112946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9683720078613478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13441275192053626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.149877766752448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5641434994519546, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0017001624886808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8703421046097076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.038998285257933335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4184930806335259, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6974943019382855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.613120958874526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9918915165859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.853866100702993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9741262165100569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.015840915010898127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19747936201571065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0396615576721282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8846760549890892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.27873417837234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8990427391275446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3782255302100551, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.343276186390271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9577926922182, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9739356694785136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28492826798980686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1986144387971851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4184930806335259, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6974943019382855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.789246463420852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6148992574754986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.885130810397392, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3750333672855582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8396369182287504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5606008331902411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7460408394874992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.957568879493873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2226195185498716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2064056538596752, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.371810601393668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.789153539255535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.343276186390271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5641434994519546, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8066712026529768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8404051418764618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42655514728817834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17508895237121602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21321633008663793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21227131243126318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7406723020748399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6967064682456672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.557954182745314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011520034781786426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2281951937539473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3943520383604048, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37465731937389685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.000684774271995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7289885322780355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0512026695269432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26084362831039176, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21826261044924627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9516006777740613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2274751284548227, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.654556113596649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03543060206786569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8570949756892317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.534420965200412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362450280811734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3677320792829814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4540326206191732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47031812244095245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3867505719356823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30332410324499137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26791363027828663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5217984740479764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0788973065756142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.200907742388558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0000472432510685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6584754697740229, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5065948949603409, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0462310015204355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03667864464139617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6353100181534511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3440067683801929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1207966040415487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5198747699065709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.010749761017918913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.718356394394076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182884450097872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1571502810169463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1010647331432737, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5694911774833777, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2547157364680246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8185225320923801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2162363922539212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8764880765129324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.789153539255535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9516006777740613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3474047029010365, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3626201477358675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5627546949351727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.829589456983785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12873379735754165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6103144152339235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.164763635224406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8364980558292716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7903232657260664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8792192062634967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9682698177844727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.227443757780967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12493425663982763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2078803774124736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9955108149594852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2162363922539212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7934509165649666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6944949828296729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.343276186390271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29699789563249346, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5908173709505454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20177867888798312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5827855328104803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2932058171323335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.572839066460712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.613120958874526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0336219650460563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9918915165859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4856044306119012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.011520034781786426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5760164693980386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6184887801876933, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.523708290976823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12481885517419844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2936727234047122, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.0446000454064945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3870765590356917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.789153539255535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2379069160668499, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9577926922182, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.040974643179762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2676897151079607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17508895237121602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2723507114336399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8171168244403408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7865699852927105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6967064682456672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3350216657993714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40302936115617516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29584283625443053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.018957946361521094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3973555683670733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7768151906669001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7289885322780355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0512026695269432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9303784324962017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.789153539255535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30139571743449334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3727379614822338, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9739356694785136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28492826798980686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1986144387971851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4184930806335259, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6974943019382855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.193738832855629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.09711376215601, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.015668149871054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8035804771547409, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10255777190333237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5606008331902411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2055572771645702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2226195185498716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5070950415109272, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3998552530830346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6656341511066113, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.343276186390271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5641434994519546, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8066712026529768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8404051418764618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.012587333463026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08947553624032534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8463432845172225, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418210791727449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1045330931064008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8364980558292716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8072095145798717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8792192062634967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9741262165100569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41896278023713895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12493425663982763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2453709912678372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7289885322780355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2162363922539212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8306674947449033, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19642455498305922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.343276186390271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29699789563249346, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0017001624886808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8703421046097076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8223191023857601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17508895237121602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16629788567664905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8171168244403408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9918915165859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.853866100702993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7389046842719118, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5760164693980386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6184887801876933, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.052987459997909, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6560234953299525, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.0446000454064945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1871420502441064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7982469406479664, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.343276186390271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8431533146503667, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8209251075151904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3259080828363726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4535932608815609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.829589456983785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5752052953832092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6103144152339235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10066737444077034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491893006466927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8792192062634967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5760164693980386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30332410324499137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28225541998545245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.873262061960614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5084671902386237, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7890670215029874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0000472432510685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6263158741307686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5641434994519546, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8066712026529768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8905525831852342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18697345908582863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08947553624032534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3440067683801929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418210791727449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5198747699065709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6967064682456672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.856165136363212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.182884450097872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2281951937539473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41896278023713895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.021303801292621216, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6547059380364824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7289885322780355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11946299752954337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3154270407768892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4956565423342891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9516006777740613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.323436873949431, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0025593915896253705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03543060206786569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.9066949325357996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2472173063487406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6324913971763173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.62022913488275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6751520808014226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0678514235594776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.009952423131619363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2780443221975982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5961962468752209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0788973065756142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.1345974652543065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12842494547333008, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.649035311436243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1868421948038184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10366918474721387, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6494755980989082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22302479619019505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9596735893163053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0392685378669404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4878568222384815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5929455001672318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.563177080458904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28038195632942897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2806371897913422, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.114156858316961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22302479619019505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8782558779756318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9596735893163053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0392685378669404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6842926939416847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20366485618949753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2382447578620939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9335412393081293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33802998544282903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9030904369521823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2806371897913422, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7629207008092349, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6605969012581996, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6494755980989082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22302479619019505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6347509952985932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9596735893163053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0392685378669404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4878568222384815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5519551747223975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12380015856624471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.563177080458904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28038195632942897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.8101859296267495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2751962294442635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1517401973515509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09844744944330808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.538734732022735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3729670315012165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4875925324087379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8427621902425042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06429243678239427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8241344189086938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5760164693980386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6650343724058609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8115594882222836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14843594973621171, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9436592066493605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9125060165259811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5684319503314406, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1517401973515509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6303179332198725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48392032200246815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.427825163709204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5942185340113647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5024516781692621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1978629037843431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2465498197012486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5760164693980386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5172898818922813, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48209799218514304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2893528399279599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9436592066493605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1978306647149042, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1517401973515509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3682405994169992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09770734129351766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2596996886230707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362450280811734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4875925324087379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12176196476131307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7790646064284283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2529583680266215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.29597626479297184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30213716223517084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.7860630390014256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7076505173333929, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6494755980989082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09844744944330808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4240676408292086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3729670315012165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4878568222384815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2022047325936212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5929455001672318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9690134499275681, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6650343724058609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4391069451459673, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5948795092923492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.555150621140583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02647487397832382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5772636228090128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1517401973515509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6303179332198725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4591814359007989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.427825163709204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3729670315012165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4875925324087379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2022047325936212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8241344189086938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6895965797304844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2194698872994967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6650343724058609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9490790999243635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29871105793924224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9436592066493605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8803952682466651, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.476220180735746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6303179332198725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3413730959327188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.631678444721166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362450280811734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4875925324087379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0603945179565013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6339795959514603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8241344189086938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1652614124892984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.01108099247944272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2877431369964425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07240238365437057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3940290707476874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23527068917787325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5697606223496459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1517401973515509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09844744944330808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7401663737372854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3729670315012165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0034072377971148815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2022047325936212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8241344189086938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.047455672370407265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5760164693980386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30945086647463527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6650343724058609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14843594973621171, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9436592066493605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1517401973515509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6303179332198725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9596735893163053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0392685378669404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4875925324087379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4832008164157336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8241344189086938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2909647173415033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7790646064284283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.269552256086573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9143159495716937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0698457891001687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23527068917787325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7135901249787784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6303179332198725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4591814359007989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9596735893163053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362450280811734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4875925324087379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.170542746262005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1325520320967055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.347937747236012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7790646064284283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6650343724058609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.107758135338166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07240238365437057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0698457891001687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23527068917787325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9930221162953414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1517401973515509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6303179332198725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4591814359007989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2915506313125467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362450280811734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4875925324087379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7349287095092077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8241344189086938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7790646064284283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1474211507953394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.256549534074816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9467706542390909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0698457891001687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23527068917787325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09397937320894079, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1517401973515509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5995724478024926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4643531288236411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9596735893163053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.355136437946056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4875925324087379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2022047325936212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17720535819040262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5689159969543723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7790646064284283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6650343724058609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1624734588650982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14843594973621171, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2886404983320205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6154546472176081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34966518934234414, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6494755980989082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09844744944330808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.427825163709204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3729670315012165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4878568222384815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6601489207124105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0566411769372324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31582436476521697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5760164693980386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28709689072819655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28038195632942897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8193544208616493, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05618827826220574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2806371897913422, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6494755980989082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22302479619019505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9596735893163053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2015637476641133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4878568222384815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0891698730840864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.072781059033618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8241344189086938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.563177080458904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4143696624255883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6650343724058609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2806371897913422, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6494755980989082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22302479619019505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834895584527002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9596735893163053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0392685378669404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4878568222384815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.055298839859494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.563177080458904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28038195632942897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2806371897913422, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6494755980989082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09844744944330808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.427825163709204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0392685378669404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.681043510797153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9556952320731464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5929455001672318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.563177080458904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675096600893945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20383784609433298, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14843594973621171, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9436592066493605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5963511995471185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8489956380539705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6494755980989082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22302479619019505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9596735893163053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0392685378669404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20921881861850022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7308325092076308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6649158665272343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.563177080458904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4365751522565322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35450664277985755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.166508797396409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042648501920887594, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.365282517314109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2472173063487406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.083639333674442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0969766610752052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6301594581487069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022038440735086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39799171901002256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04630805723243586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9913433502500595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7500323213568877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32771957547911645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2844660357551568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4894078292354301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3855960160160794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.047453657534702, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.365282517314109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2472173063487406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.083639333674442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0969766610752052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2589363398575362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24584973223057444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29246558556397523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1288456660137207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1277984091572837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7500323213568877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32771957547911645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1431339915995276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4894078292354301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3855960160160794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.047453657534702, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7894156777639374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.417438946960607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.365282517314109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2472173063487406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467723407459309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0969766610752052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2767220453509402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.325386563036086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42737185681066703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39799171901002256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04630805723243586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1277984091572837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7500323213568877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32771957547911645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41334983332508507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4894078292354301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3855960160160794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.047453657534702, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.231546649687787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2472173063487406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.569266207630172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0969766610752052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6301594581487069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022038440735086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39799171901002256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04630805723243586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1277984091572837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7500323213568877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32771957547911645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2844660357551568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7484874846257392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.306929835446688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.047453657534702, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28694638762587266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2472173063487406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.083639333674442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0969766610752052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6301594581487069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022038440735086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39799171901002256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04630805723243586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1277984091572837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7500323213568877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32771957547911645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2844660357551568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4894078292354301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3855960160160794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.047453657534702, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.610726836305662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2555767298496108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8383291417921115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0969766610752052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6301594581487069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1730511098246024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5120125643091313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39799171901002256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17140703839346355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1277984091572837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45620790887932305, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32771957547911645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2844660357551568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4894078292354301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3855960160160794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.00170343994464, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.365282517314109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2472173063487406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.083639333674442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0969766610752052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6301594581487069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.881171686439206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022038440735086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39799171901002256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04630805723243586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9085071783837397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7500323213568877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32771957547911645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2844660357551568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4894078292354301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3855960160160794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.047453657534702, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.158336277582241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1973007738111179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.083639333674442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0969766610752052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6301594581487069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022038440735086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6318561731190941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10374893733894766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5328108250884975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5601472591788986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32771957547911645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2844660357551568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4894078292354301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8377042745075393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.047453657534702, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6472852159764262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.365282517314109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2472173063487406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.083639333674442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0969766610752052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6301594581487069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022038440735086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4804097601919218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04630805723243586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1277984091572837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7500323213568877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9132802858467248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.878437779059025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4894078292354301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3855960160160794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.047453657534702, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.733348949002647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.365282517314109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2472173063487406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.083639333674442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0969766610752052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8431309935369484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7941013980105875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022038440735086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39799171901002256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04630805723243586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1277984091572837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7500323213568877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.28373970489371403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2844660357551568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4894078292354301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3855960160160794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.047453657534702, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6494755980989082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2427145925456427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1610323922840626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41357373370586514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0392685378669404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4878568222384815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7195684558569659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5210583420242066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5929455001672318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.217501448023296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.563177080458904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9964505026634407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28038195632942897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2806371897913422, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8727988089464764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4493951244733686, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9428545595110889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09844744944330808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.868883841889915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7362450280811734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4878568222384815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06655781248088272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9972059356510603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5760164693980386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9964505026634407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28038195632942897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.163516391264798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8757459795194515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.597827607685782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18200881960081844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4493951244733686, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.089101901565808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4469883083244796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3234264036262657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1815656390487133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6224525889595531, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4878568222384815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06655781248088272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48724525657442597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7418311205586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7095146361084363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9964505026634407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28038195632942897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.281495132239066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.163516391264798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25723668438065217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.305907282656499, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42511840118203287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5705075029003646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4493951244733686, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15414773431477846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31704930571258816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7847281982493294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.776971637180326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4632857349744857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34963349656209064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.775200510909393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2836620588129427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9067019979218524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.331105039102626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2965783422011394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1241431701711084, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2258761424162157, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4856962826496845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7993455761710097, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0021041125817169437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3081791115487034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9708273740089499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9250754476772873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33848848693152217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8785848991581595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1778420388904307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3838213887742299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10872632280560235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6628143329998449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.076822349946328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5428584169969675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09697945027030364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.602248333860311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19716633263341082, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9302858433448282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8132753174219858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1538896894215969, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.646016507221014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.350760491934585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6517372078603081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24007701277658433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.5162959123650275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2806345773692884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34095518677969383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.864654008202664, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34455812711821443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.076083474513471, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.365616948272639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4739743557051306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8140635528702429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06424825536515455, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8327968982793851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8247326060845783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0580254051823346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18493231554661224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3633052698948428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.506637634926834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6804147137983338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.124964782062806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.019317992545055, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.208282770549776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.826480518031107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08535261210119915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5049320291957609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.344301793020659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.982758326567708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.202491062270684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6640101269648453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7026302871133508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672000378117162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31281205064573947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7946154942481616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2339987080126142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6327229777925811, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23705367351321555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36093030339411936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23146140773275045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.081715119432772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8190838384430841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7121841579794013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6449076466683609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.534291701267427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15166673814816542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8646758275908671, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5865736979892375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022001993128255053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2924013762545286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.68568202465725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8390404035062046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.27170178717628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5333202645740696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6719329520626239, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.859062273519827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.878927394693887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3659110445329351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4623104876861708, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.864206854063106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.62870934745612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3109153671218806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33506170913146993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7865070065931824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9003112489084855, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6816515022822394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.044412306695903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7802027934711488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9968823433340864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.148911586335335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7517422076749583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0565301165057575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2768695195973787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7457655755709864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8228518255539551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5814857522592638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9167194299586838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4236516736944417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7469426996538453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.40334211321772817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2800869211192007, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.399950283095529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9647340931799466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3554876374262894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.903563673985581, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9902584584043959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12752352072414275, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41980117182583687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.239432745987513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17601698477113714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.201571261464878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2998054002202608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2526113083634791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7712765473332739, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5827789994208146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4672621525286975, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.15672130338499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1074049415837868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.390193380442573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5159800275788249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.658586997300362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4732776969242356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635579790164501, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3294388213706885, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35286323042034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7032888063072769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0742415750766183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7076727289567563, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1779386454321994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7561554966666659, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5025234285834895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7980022491927035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.829686458147987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17121216445691928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.265381181163709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.230822423585572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.656068139427632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2087985430501695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12316071993523037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.452936232886191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.346657658832185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0642504236883559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8311209744132232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9873638471157988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8625420060695048, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.637123136569869, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0977873673257892, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11331432658251411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.772870222320753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.669294325957446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.019281410872040744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3749087727122191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8705358181406548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9797560973648856, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3187266272955225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4440877023280683, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.688193501517445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4536977962013105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4818858312725061, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23377142273878865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1835867435083327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47940869408568854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5909135446316752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2500591117445107, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5832086055145678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34449008415298576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6520228166399767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47920651197408604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19891038404399952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5458157882931005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3538417584610992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.052455067570065794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2899506215972998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43004918983860185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.522276834540545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7078337627369442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.009905246986475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.378684408191911, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6655640100402063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31588898775629703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35441282970612975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4358824357313681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6391511213552461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0542584400652069, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.980220398640394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7284360036480717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8287526691366512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9049774137474832, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3979867582934526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.27837684425314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6572520704884361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2646253982394284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37163509239297987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3699548159206867, enabled: true}
species:
  - id: 82
    best_fitness: 9.997018197567733
    last_improved: 95
    created: 83
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10069, 10070, 10071, 10072, 10074, 10075, 10076, 10077, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10088, 10089, 10090, 10091, 10092, 10094, 10096, 10097, 10098, 10099]
    representative:
      id: 9905
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7440036724895658, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.103772987702528, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.012853784505855836, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2393050363281436, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8857157450106055, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.6684419301026057, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.596447887000846, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9923528366236152, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6660463359460528, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.265932851518329, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.99865270296439, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.21398992323343824, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.34376165626292676, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8587548502588447, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 88
    best_fitness: 9.401047494012866
    last_improved: 97
    created: 90
    members: [10018, 10022, 10023, 10026, 10027, 10028, 10030, 10031, 10032, 10033]
    representative:
      id: 9940
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.35843302765011553, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.023403359388350753, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.33411799413290166, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.829589456983785, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6974943019382855, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6103144152339235, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.30326077713741717, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.854246373327878, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.489291187172061, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9751867065127924, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9741262165100569, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5606008331902411, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2078803774124736, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4014469002353915, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2162363922539212, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.371810601393668, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.789153539255535, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.343276186390271, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5641434994519546, enabled: true}
  - id: 90
    best_fitness: 9.401047494012866
    last_improved: 95
    created: 94
    members: [10020, 10024, 10029, 10034, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10065, 10066, 10067]
    representative:
      id: 9996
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
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.528728651116324, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.22302479619019505, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.094135625169434, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9596735893163053, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7362450280811734, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4875925324087379, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4832008164157336, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8241344189086938, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.42703834875491653, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.563177080458904, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4105035461089854, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.28038195632942897, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0199322113875355, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1949974554840455, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.9436592066493605, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.038049976185545564, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.08462987858642909, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.45932747779399635, enabled: true}
  - id: 96
    best_fitness: 2.6662399831509314
    last_improved: 99
    created: 99
    members: [10068, 10073, 10078, 10086, 10087, 10093, 10095]
    representative:
      id: 9908
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0981933513611436, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.416314880127669, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 5.834632082369645, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1440878079468758, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.920778376916972, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3678755879362028, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.056078217227786026, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.783336392825152, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 5.130316949641063, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8531402536659699, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.2624742454872457, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4760587061438588, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0780143953083032, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.7004591237221804, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.331338427369543, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6950713237489548, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.35408520684543354, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.4182838479551294, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0666564898231834, enabled: true}
  - id: 97
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10010]
    representative:
      id: 10010
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8938298399177447, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4642092392852817, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0269838539938039, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.14862793875564678, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2984559160888227, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.17310148384113577, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.41263167653892047, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4115701653608148, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.602723792732804, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7954337559612057, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.4797792344408944, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3397844940042387, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8972511678498492, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4220026206110417, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.23896997743570705, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.1761602337162307, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6962364822438583, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7691402173986057, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.009775555605942, enabled: true}
  - id: 98
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10019]
    representative:
      id: 10019
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.781832581783505, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.040974643179762, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9305761147218716, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7636807332918705, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.14737971392471194, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8171168244403408, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6123672615982169, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4894312102187306, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.853866100702993, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5760164693980386, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6184887801876933, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3973555683670733, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5306180397767912, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3250668356155628, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.0851803571065, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3950473493402038, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8302364144552526, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7707263417531335, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2023732353008416, enabled: true}
  - id: 99
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10021, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064]
    representative:
      id: 10021
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8299139334429249, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.1217881145837747, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.656134397757318, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9873370077975399, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.05639596625776666, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.37273546664976553, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.288148085636286, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.72780315947681, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.009952423131619363, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.47692142761730394, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.7840671287112946, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4449421548448431, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9683720078613478, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.13441275192053626, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.149877766752448, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5641434994519546, enabled: true}
  - id: 100
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10025]
    representative:
      id: 10025
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.654556113596649, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.03543060206786569, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8570949756892317, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.534420965200412, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7362450280811734, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3677320792829814, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4540326206191732, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.47031812244095245, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9335326792899816, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3867505719356823, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.30332410324499137, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.26791363027828663, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.5217984740479764, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0788973065756142, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.200907742388558, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.0000472432510685, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6584754697740229, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.00022573443769569046, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5065948949603409, enabled: true}
  - id: 101
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10035]
    representative:
      id: 10035
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0025593915896253705, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.03543060206786569, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.9066949325357996, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2472173063487406, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6324913971763173, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.62022913488275, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.22957886597283395, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.512766024517474, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6751520808014226, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0678514235594776, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.009952423131619363, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2780443221975982, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.17220337882264658, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5961962468752209, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0788973065756142, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.1345974652543065, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.12842494547333008, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.649035311436243, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1868421948038184, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.10366918474721387, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 262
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25481116597574016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.592125962822774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31609452369219754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36269475092707726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1364264561815469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37901356517197304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4613760948154201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7333047777808005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13969429740419326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27046243662747216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0121293688582984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6527548747447829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5793039390129671, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5567326520132074, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16266294128208614, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5004441531665811, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3139438799441179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41220405655780534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05081238862887316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5173001088819764, enabled: true}
history:
  - [0, 1.0199992249391605, 0.018390358096070914, 0.1266205329284565, 0, 1, 3, 5.7, 20, 0]
  - [1, 6.9369122410378905, 0.0891037783790164, 0.7015696609920904, 0, 108, 6, 6, 20, 0]
  - [2, 10, 0.4302536567572383, 1.53105456382916, 0, 262, 3, 5.7, 20, 0]
  - [3, 10, 0.40662694612935246, 1.5652221226311027, 0, 300, 5, 5.7, 20, 0]
  - [4, 10, 0.4945004424765329, 1.5566552018658266, 0, 400, 3, 5.4, 20, 0]
  - [5, 10, 0.6879371344558478, 1.7506315952519271, 0, 500, 5, 5.4, 20, 0]
  - [6, 10, 0.9869668518132586, 2.0535869969275455, 0, 600, 5, 5.4, 20, 0]
  - [7, 10, 1.2952036747689695, 2.117947323388053, 0, 700, 6, 5.7, 20, 0]
  - [8, 10, 1.5453998356763865, 2.2653958784890644, 0, 800, 6, 6, 20, 0]
  - [9, 10, 1.0898443124069097, 2.0494031117033757, 0, 900, 6, 6.3, 20, 0]
  - [10, 10, 1.4827182114199196, 2.517416889674592, 0, 1000, 6, 6.6, 20, 0]
  - [11, 10, 1.743849791304703, 2.692353708955973, 0, 1100, 5, 6.6, 20, 0]
  - [12, 10, 1.7539560247933716, 2.7342120752867447, 0, 1224, 6, 6.8999999999999995, 20.01, 0.01]
  - [13, 10, 1.5676793848170212, 2.5259621269072503, 0, 1300, 5, 6.8999999999999995, 20, 0]
  - [14, 10, 1.141349159386993, 2.153272092034261, 0, 1425, 6, 7.199999999999999, 20.01, 0.01]
  - [15, 10, 1.5235236996115602, 2.4095749842732723, 0, 1542, 5, 7.199999999999999, 20.01, 0.01]
  - [16, 10, 1.3967346008559651, 2.3194527473897613, 0, 1600, 8, 7.499999999999999, 20, 0]
  - [17, 10, 1.9351770247409679, 2.573905070757574, 0, 1700, 6, 7.799999999999999, 20, 0]
  - [18, 10, 1.8832326946746543, 2.950279313171163, 0, 1800, 6, 8.1, 20, 0]
  - [19, 10, 2.0748336648148533, 2.8884866034733823, 0, 1900, 6, 8.4, 20, 0]
  - [20, 10, 1.9405324193572913, 2.91509342323109, 0, 2000, 6, 8.700000000000001, 20, 0]
  - [21, 10, 2.4384976599941552, 2.8990850242657284, 0, 2100, 4, 8.4, 20, 0]
  - [22, 10, 2.49146970480257, 3.1413469824542952, 0, 2200, 4, 8.1, 20, 0]
  - [23, 10, 1.8969210084404444, 2.7260884530934497, 0, 2300, 5, 8.1, 20, 0]
  - [24, 10, 1.856946563617131, 2.8023335976083183, 0, 2400, 4, 7.8, 20, 0]
  - [25, 10, 1.6540899513770884, 2.3916796841404664, 0, 2500, 3, 7.5, 20, 0]
  - [26, 10, 2.0986310367864096, 3.1676256141709307, 0, 2616, 3, 7.2, 20, 0]
  - [27, 10, 1.502079596775038, 2.5789463645793216, 0, 2700, 2, 6.9, 20, 0]
  - [28, 10, 1.5641410204097708, 2.448719171470437, 0, 2800, 2, 6.6000000000000005, 20, 0]
  - [29, 10, 1.4367075935002078, 2.61187621668419, 0, 2900, 2, 6.300000000000001, 20, 0]
  - [30, 10, 1.7952676688215008, 2.6626036544411367, 0, 3000, 5, 6.300000000000001, 20, 0]
  - [31, 10, 1.4798498102666386, 2.556424087289174, 0, 3100, 5, 6.300000000000001, 20, 0]
  - [32, 10, 1.373239738283593, 2.5468939248610147, 0, 3200, 5, 6.300000000000001, 20, 0]
  - [33, 10, 1.765754324639834, 2.6385814659301268, 0, 3300, 5, 6.300000000000001, 20.01, 0.01]
  - [34, 10, 1.6668435795137428, 2.3034965148930477, 0, 3400, 6, 6.6000000000000005, 20, 0]
  - [35, 10, 1.749399579719674, 2.5582932835612957, 0, 3500, 8, 6.9, 20, 0]
  - [36, 10, 1.5096127562647883, 2.3629199094828492, 0, 3600, 7, 7.2, 20, 0]
  - [37, 10, 1.781058686569244, 2.4015419558425557, 0, 3700, 6, 7.5, 20, 0]
  - [38, 10, 1.5555798353688874, 2.4530159079846054, 0, 3800, 6, 7.8, 20.01, 0.01]
  - [39, 10, 1.6781083486354695, 2.6239986911276856, 0, 3900, 5, 7.8, 20, 0]
  - [40, 10, 1.731662407972285, 2.802717264615939, 0, 4000, 7, 8.1, 20, 0]
  - [41, 10, 1.5227581322424524, 2.33645544796361, 0, 4100, 5, 8.1, 20, 0]
  - [42, 10, 1.4922468280502161, 2.2033644126997336, 0, 4200, 7, 8.4, 20, 0]
  - [43, 10, 1.7479646749374824, 2.604151070671961, 0, 4300, 4, 8.1, 20, 0]
  - [44, 10, 1.6858225437144096, 2.361953280544476, 0, 4400, 5, 8.1, 20, 0]
  - [45, 10, 1.4182480126663501, 2.221236956653949, 0, 4500, 4, 7.8, 20, 0]
  - [46, 10, 1.3572290076231843, 2.378878054530437, 0, 4600, 6, 8.1, 20, 0]
  - [47, 9.831254526630017, 2.2189289379973283, 2.7017540953741523, 0, 4755, 3, 7.8, 20, 0]
  - [48, 9.831254526630017, 1.2845471796850134, 1.9770583497644576, 0, 4865, 2, 7.5, 20, 0]
  - [49, 9.831254526630017, 1.8537678397270239, 2.348229864059489, 0, 4975, 2, 7.2, 20, 0]
  - [50, 9.831254526630017, 1.2583728077588705, 2.0900254360170423, 0, 5063, 2, 6.9, 20.01, 0.01]
  - [51, 10, 1.4243978173825982, 2.2046133502157685, 0, 5183, 4, 6.6000000000000005, 20, 0.01]
  - [52, 10, 1.5227714971191073, 2.2438123407139345, 0, 5242, 4, 6.300000000000001, 20, 0]
  - [53, 10, 1.3879281600458477, 2.106167666148976, 0, 5325, 7, 6.6000000000000005, 20, 0]
  - [54, 10, 1.389708512086857, 2.2348215331013424, 0, 5429, 8, 6.9, 20.01, 0.01]
  - [55, 10, 1.7492456971407304, 2.4346634380294643, 0, 5523, 6, 7.2, 20, 0]
  - [56, 10, 1.481889195966302, 2.17539657856082, 0, 5633, 6, 7.5, 20, 0]
  - [57, 10, 1.6857459753821877, 2.5869245475172207, 0, 5708, 8, 7.8, 20.01, 0.01]
  - [58, 10, 2.3062049871828147, 2.7641477896276547, 0, 5811, 6, 8.1, 20, 0]
  - [59, 10, 1.9912122451159788, 2.7833455906664675, 0, 5919, 6, 8.4, 20.01, 0.01]
  - [60, 10, 1.7773983236681925, 2.479340422607989, 0, 6012, 5, 8.4, 20, 0]
  - [61, 10, 1.7283375163493926, 2.5499122008713724, 0, 6125, 5, 8.4, 20, 0]
  - [62, 10, 1.7218956233056202, 2.416463150090885, 0, 6216, 5, 8.4, 20, 0]
  - [63, 10, 1.7545748907622778, 2.498388398556816, 0, 6324, 5, 8.4, 20, 0]
  - [64, 10, 2.3748138507847996, 2.7043693976369285, 0, 6421, 6, 8.700000000000001, 20.01, 0.01]
  - [65, 10, 2.110615983770395, 2.945258562870616, 0, 6519, 5, 8.700000000000001, 20, 0]
  - [66, 10, 2.366274809362986, 2.8494427385685746, 0, 6618, 5, 8.700000000000001, 20, 0]
  - [67, 10, 2.33012846074912, 2.8537122125617147, 0, 6717, 7, 9.000000000000002, 20, 0]
  - [68, 10, 2.701565595304516, 3.2046574383269144, 0, 6810, 4, 8.700000000000001, 20, 0]
  - [69, 10, 2.221892068958983, 3.1153972679857955, 0, 6916, 4, 8.4, 20, 0]
  - [70, 10, 2.2061929489557226, 2.7831695140574744, 0, 7000, 3, 8.1, 20, 0]
  - [71, 10, 1.6182324844027525, 2.196854390770769, 0, 7100, 3, 7.8, 20, 0]
  - [72, 10, 1.6124389708167035, 2.4585825025703483, 0, 7200, 5, 7.8, 20, 0]
  - [73, 10, 2.3943446373917094, 2.7840061657114044, 0, 7300, 5, 7.8, 20, 0]
  - [74, 10, 1.7310020519612253, 2.4065270028230246, 0, 7421, 4, 7.5, 20, 0]
  - [75, 10, 1.9427533375075112, 2.434167897724817, 0, 7534, 5, 7.5, 20, 0]
  - [76, 10, 1.5611779860656287, 2.2642734107479665, 0, 7623, 7, 7.8, 20, 0]
  - [77, 10, 1.815742439014263, 2.2900181681579594, 0, 7700, 5, 7.8, 20, 0]
  - [78, 10, 1.59650769216054, 2.317644177669121, 0, 7823, 7, 8.1, 20, 0]
  - [79, 10, 1.8311384769547525, 2.416378274267592, 0, 7913, 5, 8.1, 20, 0]
  - [80, 10, 1.7526609121362082, 2.2660329485390904, 0, 8024, 6, 8.4, 20.01, 0.01]
  - [81, 10, 1.5921495238253491, 2.291847957693867, 0, 8122, 6, 8.700000000000001, 20.02, 0.03]
  - [82, 10, 1.8548808351473902, 2.4625993174429603, 0, 8224, 6, 9.000000000000002, 20, 0]
  - [83, 10, 1.92184413804932, 2.2881164076553935, 0, 8321, 4, 8.700000000000001, 20, 0]
  - [84, 10, 1.667017440512401, 2.1289924064266432, 0, 8400, 5, 8.700000000000001, 20, 0]
  - [85, 10, 1.9224191227207508, 2.0807857811275796, 0, 8500, 6, 9.000000000000002, 20, 0]
  - [86, 10, 1.5976550460241847, 2.1204691761908334, 0, 8600, 5, 9.000000000000002, 20, 0]
  - [87, 10, 1.419470442918202, 2.176452130487544, 0, 8700, 6, 9.300000000000002, 20.01, 0.01]
  - [88, 8.375803246125079, 1.0279345627083751, 1.8330081948738945, 0, 8800, 3, 9.000000000000002, 20, 0]
  - [89, 8.375803246125079, 1.2614944996539195, 2.079971968431765, 0, 8900, 2, 8.700000000000001, 20, 0]
  - [90, 8.375803246125079, 0.741915512432822, 1.750494362936395, 0, 9000, 3, 8.4, 20, 0]
  - [91, 8.375803246125079, 0.8617152207605172, 1.7766289909488944, 0, 9100, 3, 8.1, 20, 0]
  - [92, 8.375803246125079, 1.248994633297134, 2.0474232305334112, 0, 9200, 4, 7.8, 20, 0]
  - [93, 9.401047494012866, 1.3954725979856848, 2.221932169386593, 0, 9358, 4, 7.5, 20, 0]
  - [94, 9.401047494012866, 1.3272370599419703, 2.261835117038207, 0, 9400, 4, 7.2, 20, 0]
  - [95, 9.997018197567733, 1.6047203336894356, 2.534264497798045, 0, 9563, 5, 7.2, 20, 0]
  - [96, 9.997018197567733, 1.4755259645921108, 2.1075671843612596, 0, 9600, 6, 7.5, 20, 0]
  - [97, 9.997018197567733, 1.333393658513026, 2.2796011875811315, 0, 9700, 7, 7.8, 20, 0]
  - [98, 9.997018197567733, 1.3866077670284158, 2.089610014734077, 0, 9800, 6, 8.1, 20, 0]
  - [99, 9.997018197567733, 1.3823277103610894, 2.140267977557316, 0, 9900, 6, 8.4, 20, 0]
# checksum 923da05f9a34aa51
