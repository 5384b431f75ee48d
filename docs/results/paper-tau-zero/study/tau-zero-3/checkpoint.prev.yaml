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

rng: 10881221991367407812 13208348596239960632 616137133120252504 5619800706788787297 6771808773322282944 13363929987322684486 2481054381377453526 9225300925891291270 8913578385315788210 2970970259742278957 16697548892817534774 4733656185981224799 3074300228089603025 9224206745501332123 17627014353524161115 12392291318813040206 15195781354317373632 14274673059582941462 1895232871061747715 1044144840389001104 282877932806342996 16195863773649152527 12065510671794066687 16270426574297859977 16330929103600253747 2557117799855228875 2861329791348187965 9807983092967239480 12941469060361013371 13862384704752310132 13965386874228170126 1539563521266607097 6610096693352846693 8327678904348236077 425081425049803713 16004921789863939813 13431616349708468507 17870957254451947712 2296178159559313967 13028526521611008212 13151720448075471686 16133004975152661718 3850972493383029406 14192716912566826013 17049348038493632684 12903381954499853318 8470716211874253708 3021809357210809887 7488720161111575212 10069132560181547754 8403138140615658408 11159701877821373266 18363317524965348296 12812879799285466917 1746796275045065895 6214420710138170673 10266271249142081820 16592751088562610158 8115993723123759277 7177421367522748689 1520859714714938339 8308015075209203754 10592086892111951539 17133946673178022518 14921217432664477295 15046776163154007703 16503084300753184575 9121025845020392400 4259035634022454728 11143652783256268690 14242636199918183112 2486981192894723781 10906527558120335589 17693396676152855997 15636250426240899323 16713341483826756221 16799841511678624878 16296820982625332331 2431503789291833219 2242009990223748120 642509648000243411 2873703318345678719 4338338526018999389 5196581126250804962 1104179169457972411 9950010347883074459 2410298363059197713 17927263030436872981 640341424330205625 12087361385629181635 11731978011234053387 16871960100548399815 15428371430059716765 17639776678641584827 16902057376285402221 16443332219676775076 11678351905491286103 2920896884070199013 6793886199806148737 9020319256424791569 6739026435212780510 17086205407850297799 10218902678426904489 1450933171064776927 8589123560793953730 5292426737882539232 6323931843886437418 6653843664023972533 8346587183437728002 3476883324681449376 13286610476917138493 11571925754134577300 2523143314255968039 10342825798402527316 12796725819270135433 8573032184603950675 5593304090158480161 14853605125788001387 18358724254742853888 10677767320410106376 1366852024852640663 8758827000811171684 10593878726289246327 15098368401146391110 9194868078322191406 12705170283152567721 12707384581833344415 17699993946545934274 8349648396182020271 8190483999111099003 3044009388295479189 10208984501623070730 9416212321880312643 14666791175720655033 17844325305431262702 3663757542230387978 10883845059100019876 3562013582889327297 8902800562476701958 10522869285530858373 2795594610043403676 661615845934221228 15281243481023454802 5895112825738512252 13708559662711680949 5429926920501852642 14214601961529871627 5745045524842623648 521704628715126579 4730488148795164619 11327207223511029019 10116753709289115501 7928830702910023057 2859956541848189512 3478866894656735575 16030288976802600154 4972131208350521222 2605117410062041145 5636742116520074734 16722906145065009709 15408454586473352456 854528132488635676 5546284460205147604 8718368057688219234 3351039294905633795 13963007872062633402 10404125018155394215 18006964475868338487 3557577023359422480 2434016264466922683 4325109374765147107 4912922825461845830 4231181054628033439 1483999551741225496 3689243067561406464 9641649692122643342 12400128819501691169 2226749277822671354 11012376440857271975 1467633047025384602 15971253742136907079 13857671123075237508 11647482123151313653 13301122846831668699 4336979158907836158 7017158650642045224 16334387225693714954 6907380323003448437 4912112328833801530 4641943593130939831 2236244289036724452 4009311340417881689 1915154150631099997 17379551752341230293 7245538262401650402 14978240011281365480 14708178022014101993 7478067017889938367 3458015559135725669 10200066436693719285 13359290824082135290 14887992214393351028 4282835673098917264 3716045797744984172 13174815099793670994 5259428792804765798 18164085392614785832 869690468010543436 5609319791258558801 1080955322193476581 15347493530746914056 580963079418456341 2072382074265994125 15474302074729212096 5050181749252381729 16351554451162138760 4201535949570663810 16477351067746161551 6109396566043673576 6215501956296657169 13478873409142900571 10770760373332487137 17502239346801414018 2399038243595782687 7379087900252960674 18335417087168609514 11919176942512814128 2121005577770872570 899768050182169220 15247353913985270916 10815382617215065881 17947154731591709301 7077846901115714280 6549229372209715595 775656330277786042 12391475572148900513 8758826965995587770 13202395777756692753 722145627541955196 454341886317542168 14044214301099944254 15942634078695825328 8608896390802156681 11480296493890315549 3029935293053773779 12280878169595968938 10098790086585713702 15483425175955608353 13702418867483823770 1247430669457044320 13565556460013201041 3794094598665545447 7773814728197498556 13197581976571959999 4676107511325231100 140989236221666776 9178589635210585938 6695710322180110932 13940348207304716683 15803694693182609971 18316154621816864457 5960400634582556930 10029122408317488280 9690845532678700212 4904561914989295737 18304520520062731404 252922311828749173 12555457483892261033 13860851223783853830 12427179068642674969 16680272805724219669 8929869554623105953 17425842328336060614 5938063711200897787 2252609242917981700 10260539855606794147 16237538304376247957 8191621001566170191 10013027650231383697 11279164968878099131 2136754439765797063 550856779368723177 10055140797643658041 3069448992722660376 3739974038787068943 13588406973239255161 14980130840660694978 15650348874498932969 8670148769432541304 2333424869061140821 17367397235328751734 16215529157868012140 16289523608401952984 2181964054677749234 1222937749686278386 13128962966199524945 7756335224623338486 10076313645000488709 10667937282456630689 9386510013672851394 7093206943480472418 5922438502805239980 10657158633465747352 8954320221634618611 3119511050665932787 3278095495220033166 13847999906676608941 17886447492453737228 13007474117839974842 15146419002160493648 6989371780937954617 15646236127506098360 1
next_genome_id: 10000
next_species_id: 137
threshold: 6
innovations:
  next_node: 10
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21]]
  splits: [[0, 7, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.331823302547845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11712543744242876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9686864648760047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8868506273110892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4087014894807681, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1029353193119644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46343510526609943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8256133947007185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7948452916637476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1724353694612324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.280263173782639, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.026247454392195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0690508896143114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3632764466894134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1270977124755621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1576066319228953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06441990216036164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8711579676099024, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6028588140276925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1244720839341629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7731715400313408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.026247454392195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5149944584925297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1609865787758436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8266271285483999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9158953624067526, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0481882528605677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2707843107301238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1724353694612324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1886481806834366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36459388624315114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8000536963773577, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.858122740880687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.264301488883752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2120454986469169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.680140817086334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1724353694612324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40891804715914704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.181064933558136, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.026247454392195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20801792964753596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8256859454309442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04349191070837788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1576066319228953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5985047528536064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0057381473071783096, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.916718461216989, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1424890772406395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9843170864350733, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1215498865876725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.561055215890272, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.076148051279288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.331823302547845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8772500763152444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2930222718956514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37286642353359134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47633629882754136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6395073272744409, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9486442167394309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.482045885819169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7949069286401982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.644354717073361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1970297057137998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5985047528536064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3442614591850143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20353328522379588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.254752294743307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.062979600289792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24377363528632262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0995364781046035, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4485184324037048, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7096882642736535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5149944584925297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8906455949956569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1609865787758436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2925464776500102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5985047528536064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.440598356089265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0481882528605677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9040292176330924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.126554444125194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18768093103776362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5919813454620382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23600773328500957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6151689506893651, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0819084238951584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.758702347492166, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5888304748202615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0680003210798645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23138244676873299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1589312307071753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.625331196224779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9586333171456893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4719245290004317, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7254747741196277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5631615525318567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13670434107166374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1609865787758436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2925464776500102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9158953624067526, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0481882528605677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.6693035054870133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.126554444125194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37529706500358906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9526236185972743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7949069286401982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6630047381711437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.566919321305738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.298361350817922, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04349191070837788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1576066319228953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9251138520018278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11578977373021729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5087431992327938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1821091983013208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6990887144311844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1215498865876725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.250694988597542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6737985262979436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24653352705295495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7181529710866699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4259043404677681, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1609865787758436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9238362850121542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5985047528536064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13684693661848857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7948452916637476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.839514079942681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5305960339396805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0819084238951584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7949069286401982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2213523349408324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04349191070837788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1576066319228953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5985047528536064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3974578906915099, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7114259610809549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.40229114370245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9843170864350733, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1215498865876725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4372783493047612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1712952740344378, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7949069286401982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5198591782404197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44186578769117424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9238362850121542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.030609893692033208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18720900444028366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1424890772406395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1821091983013208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1724353694612324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1215498865876725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5182237481652622, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.054473647285395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.002086588816948, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7096882642736535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5149944584925297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0497780419718084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1609865787758436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2925464776500102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5985047528536064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.496752976237453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6890086830043964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8858038351331479, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9040292176330924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.126554444125194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5919813454620382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23600773328500957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4732247939315388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.758702347492166, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.331823302547845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.395323070888534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12721216390775747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2925464776500102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10375512044482504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31698348104447116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9040292176330924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5919813454620382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3862785607620705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0819084238951584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1958589522029914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4330339815471296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.36433018743813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5060987108330979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04349191070837788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12820064134092884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1821091983013208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8119530850272352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.282513463473688, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.026247454392195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6005920326505403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.362039531646407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9238362850121542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45351446684227026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7948452916637476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7472349904051674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1724353694612324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8907249718730332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8275585174859648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33749417525807474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7888477461955425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5866803280076229, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.676296711843177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707751338601287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5282289871326347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8174620762038167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2630253277325616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3346255435110512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.352587760585253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07485963545821889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31625586909179676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519426036132371, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2510073525154883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9812183871536917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1973643360739783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10867491169136542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41545123996424016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21038866328723632, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.962436046127355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0172666009738387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20116478932397763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7530624559628962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072898555247446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16009555689322708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4305324950219296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707751338601287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2510073525154883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5267796278332613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7685239648844786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8749514198691677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.86693825804627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.678759576870872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.676296711843177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04595590169409125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2429597804219017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9629275410400339, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6145187616338287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1951569932189927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8174620762038167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43391436004865724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5394059472117745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.86693825804627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9410049224874353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.676296711843177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0056407572210233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9298297526548978, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5282289871326347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6145187616338287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16619681876779968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43391436004865724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.785974202831344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5027882885010087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.259202144090173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.678759576870872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.199347212595381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9298297526548978, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9629275410400339, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6145187616338287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.238704597666518, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8912165231906862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5817821111011279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13983072264812357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7141678019124073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.678759576870872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1588945422011796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9298297526548978, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9629275410400339, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1350842358719797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.044188322611266706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5207991888598207, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8174620762038167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43391436004865724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8798537706060607, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.747138160852872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31625586909179676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519426036132371, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2510073525154883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3985057444657607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08506545003439386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14518831061392817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8021503477629346, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9926014981539715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08249675186375482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4240745397642427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.472108253049785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02014952624138569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.684012032739333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9943816459452981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2920168074506762, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2980239136660785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7098668676752248, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8224531634776227, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12672233953985163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5085108130367224, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6906892215585189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12325160003025987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.45139933127695625, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9554566784093723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5246604502576417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.747138160852872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31625586909179676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0793687091044113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5086558395002347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7098668676752248, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31757672440576334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.466374732408836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4327563305887388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2057271215400419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3574545305618617, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9669692102736027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3346255435110512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.747138160852872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07485963545821889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05074983125361443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5938324706548694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2679399279912904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07116377732349588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8113027583442959, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10867491169136542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06427189653805598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5838769049568544, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2367979051700443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16271773131294776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.828370534205714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707751338601287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.046990072277710404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7442287773803014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8174620762038167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7280652005090659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1279686622435588, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.160458708591532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0896918179492559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4240745397642427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6475694189531866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4254052340842909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.472108253049785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3788026659191463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16583762662595264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.684012032739333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0880866417996518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9812183871536917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7098668676752248, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.01750108514769952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12672233953985163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08572694285301163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06516601779537368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.48258222258673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3346255435110512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.447993290839078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.766495304599995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08102922667796827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31625586909179676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6879740177186765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2510073525154883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2902087639845783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2980239136660785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7098668676752248, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6472067477948628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26821013750192274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14744796896763168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.061355236584091866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.45139933127695625, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4367559133222592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08473962035167026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3603505306471684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3379036066319947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.221832633529949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100944830598905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5282289871326347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.146436700695831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8185767346725716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09172947382741856, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2482846518741995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5375465864849804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.176416956385352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38702419352576223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707751338601287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4095052488936789, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5584577129417432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0440530189355717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9926014981539715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.435755107329209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.177197386110649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7016241821212184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.747342591365492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.676296711843177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31625586909179676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6519426036132371, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5282289871326347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24399656083466803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5582105376020048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8076364761028183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0664780663919533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2852596656622985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6013975218228143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008633544048871844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48772267245751166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7513067786541624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.704284647924313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965429300845793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0425708195497196, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.219907486483299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7703304823020347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1059451343016347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0263882993717104, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23888844838433954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.333599716675724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07397877918323459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.111167653124582, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6853180877455247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.926594571790411, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6925882206712126, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0664780663919533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7703304823020347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1059451343016347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7368601329286426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.333599716675724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08634382222131554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6879675571160457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.709648892561711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965429300845793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6375309055862273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.610144965335683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.810863736869724, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.219907486483299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7703304823020347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0699934016682433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8255114513662277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01682945662239055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1059451343016347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0563896802461081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23888844838433954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0179907592103805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2900108822927758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6606058015639453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965429300845793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0425708195497196, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0664780663919533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.864900900073369, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0496289964445162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7100264489554637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008633544048871844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48772267245751166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7513067786541624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.704284647924313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965429300845793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.300466241452131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0425708195497196, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.219907486483299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7703304823020347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7028850328643277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06993866493501666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1059451343016347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8454645824888227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008633544048871844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.333599716675724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7513067786541624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4496889759744724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.530260382629348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7831591939180285, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.219907486483299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8003269459062783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7936676248961685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1905390770370168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1059451343016347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23888844838433954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6351703628169807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.263997098329811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7513067786541624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3807902556916214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0512807972860414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7831591939180285, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.219907486483299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2210664358871433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4425468122368389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6013975218228143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008633544048871844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48772267245751166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7646755497733966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7513067786541624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6895103422270643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8753574228854788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.294740040372063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.615118959041921, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7831591939180285, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.021292682985003974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1917567598439835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1322514678940976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0386148246777318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6013975218228143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8272359154468898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48772267245751166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7513067786541624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.704284647924313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965429300845793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0416362665605767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0425708195497196, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2982243156986112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2852596656622985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6013975218228143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1472571178380715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1671687735078895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7513067786541624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3807902556916214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6841972688373676, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7831591939180285, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0664780663919533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7703304823020347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.969350504247555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5833417450084475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6013975218228143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550726042116128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.650769874179346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008633544048871844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48772267245751166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39952072650790454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3807902556916214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1852262528986808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.336566792553429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5378191528838805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.119680176976711, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1077895819031283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8986297146149211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.333990928518249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2766411376436667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36598861641653246, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3279090018957159, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04289332500945503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4178919247662622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6145302176803162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6517283696802638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.6404689319782024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29294801049324115, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46511724761895146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22822753289133635, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09181535456033196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4436522977295791, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17041976140496695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.333990928518249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.59365234186948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.526305572709196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5063799726067444, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.323858954243568, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9361252880973454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9420847750885317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7046247430083702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.06595751346385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39995842820226546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.932172024360044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31894808065066815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25465721808848296, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24709731816011882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9361252880973454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5192151359392496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09999939911571132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.732008144110204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39995842820226546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2501334854965944, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.552138418384676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1077895819031283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9125503776607053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.398195851621341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8986297146149211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33079688407469976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18461011021202745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5653601146811251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36598861641653246, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5509850234862477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3130736426803178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8986297146149211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.333990928518249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.325920106559916, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7950361309221116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10152492409351666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9384271052860045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4930254699044001, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46307805156576626, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.611666612436446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37950192736178945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39995842820226546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36598861641653246, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16849208883967645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15561622431911626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9361252880973454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46443412160601455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2404167862221336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.134495858062441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3242141899499276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2754492127459857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4014391205151564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4630247691154524, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30181329754953423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9361252880973454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9392588031743538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13172480732998437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2004523582983584, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31958081273679373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.15167923150437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48844530170990064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1488511843244247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5411801828091106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07805409122081464, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5022330685865557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41592311904709184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29592200373226585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9726466198933506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.795684718863739, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.333990928518249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.3840351234563455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4867067686564386, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21162387017265782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04860882992616361, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9005993997732584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9361252880973454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8444597980083348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07374739703082722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.617289377060695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.582359606582743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.079619714421797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2766411376436667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1025398742192274, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0185994143300636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0890827235741956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.629648207389375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5555479342298187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39995842820226546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2051895496421283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25465721808848296, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9361252880973454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2483145852797981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.054988934958576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1131367735682467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.461027732367608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.652447724414462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05465984351146935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39995842820226546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2609261447485418, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7852885458242916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.800679367956828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1666940163294526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395439986041667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8443036192788294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.632939939685857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29395790953271184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.667472581974294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4446813923162517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0305922554865408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6229608344621205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36598861641653246, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.26285138468783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7702724577576854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3699350556186396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1270492422181717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7546303488486188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8406688091956813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7949531418973917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2230361100732513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2828438105445943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8481853820339575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9688655426193236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7043836287839861, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9811291584730117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0143403880665238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5829241898137978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8788569156931685, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5840539104566971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3225530494543758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5851038591733058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1527195351457982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1225173381784601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15409512463838348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.602169506640426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1667292408250769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3830136850643981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36301878523129216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5248537276162573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8442701879140257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.616483832220414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0820060626538202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22045591455025562, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.031668273765858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.269692687110168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8111657155076837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7676331485537143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.007435936093722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3699350556186396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.329900716309689, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04186224476653974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3482384510033842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8736467925421967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5840539104566971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2086973796323034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5851038591733058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1815162408590498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7339275594348956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15409512463838348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.180444618694652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4896904668034061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3830136850643981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5572083864873097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9253692307067021, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1634109054220945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.628052611401537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6079623099617775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22045591455025562, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0459928437461197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8637369592335173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7702724577576854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3699350556186396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30632636011723724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7482932951545345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5481247325701832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5388871025200215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38913416458314587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5331049112615935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4775843461749163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22458854688499513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0896715267029407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8481853820339575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9619544141867182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.937452307922576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23652336591220857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2631901175001226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5515864901550079, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8788569156931685, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.992031417092833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.285991993078765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7702724577576854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.789035893572684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5239559064312314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2828438105445943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8481853820339575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9619544141867182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9688655426193236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.564822537131296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0143403880665238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0149015341504923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3291209146503435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.497564587822084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8788569156931685, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.930539855820059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.26285138468783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7702724577576854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3318515203396996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3699350556186396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1334462566527713, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8977187104597508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.434410385369138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8406688091956813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2939534677085036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7702724577576854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6568063046201087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5786506153920213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2828438105445943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3448360562772006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2963323488518081, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9811291584730117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0143403880665238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3577326856425922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.593063882790209, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.733470310843925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.285991993078765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7949531418973917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2230361100732513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.001242576533225792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8481853820339575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9489295606640389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1690799846274325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.358978551821947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5829241898137978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3291209146503435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7039853455318374, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0167801928075284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4243142295472442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.285991993078765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7949531418973917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2230361100732513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.533516638782208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3699350556186396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.301935198236736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.170649460667515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5829241898137978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3291209146503435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5840539104566971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3225530494543758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5851038591733058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.898422733645339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1225173381784601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6806086910209189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.602169506640426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1667292408250769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3830136850643981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5572083864873097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5248537276162573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9811291584730117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1714395400342935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15306932995821754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15109430421693443, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3548057103781799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20461607822506012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9515655397218126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8351398463120767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3329895299742125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7880554633820256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3747505242579959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04624576953831516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9199005990250706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9973021556323591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.443629922337363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.26285138468783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3111867313459507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8498551889954151, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.001242576533225792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8481853820339575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.768120078098198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6300008880504668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.564822537131296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.358978551821947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5829241898137978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.048495150323165315, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7149658351014285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.733470310843925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.285991993078765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0404166064419496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.536221777954597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37927100569534006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.939596596792087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6109431206057412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5454783902698943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.774528798505039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.564822537131296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.358978551821947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5829241898137978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3291209146503435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4525126372425776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7039853455318374, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8890431578148204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.733470310843925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.285991993078765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9262462668590512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2230361100732513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5489107188381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39558622223569634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39870456447119673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16930270573239314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5000838798925067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.564822537131296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.358978551821947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12939017738345782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5894552051046813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7039853455318374, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8589687265572707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16917968917392623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11834640091082615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4414021092755025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2971568732454384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21074771931583292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4840959521517932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25793636116371854, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1465794474980864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0016468061066595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.151329383707076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9544389162105804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0869911637748495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2259497447128402, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.821654923266716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.562645363608329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6549487147109256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.516951842460633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.435240059680805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8991512907427035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5315123555057806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43246097602923206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35821422095987276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4416023977612865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42464052015328496, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44429278618385804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8589687265572707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1450372580589077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16917968917392623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4907353808113928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3001923322929838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5075153605668192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4414021092755025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3284727275486214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5327397818293202, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0457396228026774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.479198291810401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21074771931583292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4840959521517932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012953521839093207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6592570595381129, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.011245722476131897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8831433370777091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6860239646220401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.151329383707076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8410460331928524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0869911637748495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.821654923266716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3278636183005643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8989800995137036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.516951842460633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03364215063577536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.489762364054806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8162623982391193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35821422095987276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13398459275402796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.430699594471513, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8869443231206404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7120292633691068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9979060063682783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6510142756506696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4694890905496185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0914770950566637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.821654923266716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0035780881392222, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2983520505795347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5946393726209689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24610706188505693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5433018258788023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8179125633366545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3112193614258915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4840959521517932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6137703519335911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.430699594471513, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8545962755733685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3505919325477824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4291736460727652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0239931142045196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.255787246662764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2269672450070251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8028203424785956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.151191749767788, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6175921495094168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.140268755154536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6828344903597965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5821796151748909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04565011403917374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2865083662728011, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.289212144357601, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.129697465400481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.997666005105819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3106131270545296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.50077711724875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4895836189761444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8028203424785956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0175222071293604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15949653487234006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.494999211867571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5821796151748909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18943357489951052, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2865083662728011, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8545962755733685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8143084723173523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.603696321043007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.363260322906278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.131203016335974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4895836189761444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.882363696987587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7991994429196136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.058525187030002784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4404509841576215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0594734418502516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5821796151748909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6044887732503659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2865083662728011, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8545962755733685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3505919325477824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.997666005105819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.132900158138785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.255787246662764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1411168529420055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.312215807985538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3737430248645788, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3465740946066418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4502790532669763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9143967268515736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5821796151748909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6044887732503659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3099689836816831, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8545962755733685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3505919325477824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7322067558370786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10923402604271737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1207346353604557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.255787246662764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4895836189761444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8028203424785956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0175222071293604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15949653487234006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0594734418502516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5821796151748909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6044887732503659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4273588322187921, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8545962755733685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3505919325477824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.008767959359396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1207346353604557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.255787246662764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4895836189761444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4397059570033197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3801679321426308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0175222071293604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15949653487234006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9050237703303494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0594734418502516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20884609795160558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6044887732503659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.62742444895821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01624838631343478, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8545962755733685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8618744248846999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.997666005105819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1207346353604557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.258081255152341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4895836189761444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10362379171801478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8028203424785956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0175222071293604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15949653487234006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0594734418502516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5821796151748909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6044887732503659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2865083662728011, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5575436993602242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1587248037264897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9433713159889553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8451430695173148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8847669075518065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.033631621424343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30267565119347717, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35921984295497844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09343025669577629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8756286397625455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1587248037264897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9433713159889553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1693372139501017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.963186652758415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8847669075518065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.337695314170297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7060629976549934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.254528912777118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30267565119347717, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.392544082959278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5311466424148805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6420101528349291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.328929581478586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5724729644013196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.282611409071198, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.332631719779243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8847669075518065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.033631621424343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34559910410347316, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7234264742688419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23691253837486365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5311466424148805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.75764157635181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1587248037264897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3607333859753403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.812840473507582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7619680281502554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.429079218052831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7650994632651074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6293509850080451, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34559910410347316, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48208499716539177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32400153265023524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.971921543408019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33305542116150944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9433713159889553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8451430695173148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20697262704680042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8847669075518065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.599521565071902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.033631621424343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4104484704040232, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3069553541546344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03157750510693827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5311466424148805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8614459455614687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3707439126976146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3607333859753403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.812840473507582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9956876412749172, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.653254801487758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9985184044273394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8297481539137357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.751238828471534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6074734967601765, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7234264742688419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05191584926825438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5311466424148805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.560546972255822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1587248037264897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1400248045150816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8899388644150283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4708896763209662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4079234278724413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0183456308364054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9985184044273394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8666414137944507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7853400350070885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49605924981097155, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7234264742688419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7956947413828404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5311466424148805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.560546972255822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1424483920368806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4605300816787592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3607333859753403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.812840473507582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4796887759096538, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0183456308364054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.314389735644923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24810769625308804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.660615362591837, enabled: true}
species:
  - id: 104
    best_fitness: 10
    last_improved: 81
    created: 79
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918]
    representative:
      id: 9815
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.3617675951462718, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.331823302547845, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.10168368800924954, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.186913302650492, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5290326144490476, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.16903232979416305, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3750861825201396, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2864952640548577, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11712543744242876, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.08297468241905548, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9405204258415654, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.846941722933784, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.4818796883742116, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1215498865876725, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6069273748908526, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7282767777920327, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.758702347492166, enabled: true}
  - id: 107
    best_fitness: 10
    last_improved: 96
    created: 80
    members: [9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935]
    representative:
      id: 9818
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.5521619844091954, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4650617882702976, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.12887802313008376, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.425295518303157, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.86693825804627, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.678759576870872, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.676296711843177, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.31069443882599435, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6968871108065303, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9298297526548978, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9629275410400339, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6348231432727114, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.838488954723787, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.31595462295875437, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6145187616338287, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.238704597666518, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8174620762038167, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.43391436004865724, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.35316583278466895, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.22966120651840852, enabled: true}
  - id: 111
    best_fitness: 10
    last_improved: 97
    created: 81
    members: [9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946]
    representative:
      id: 9842
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0285066928633548, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8683200127772521, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8727823219113013, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5000411360950843, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.17923892711287137, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7388873720459465, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2112512839997942, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.565847711837848, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.41110566336749377, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.175364754907508, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.23888844838433954, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.2391339668352943, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4677645343375656, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.1126540732426347, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.704284647924313, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.359058457024424, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.863781381883221, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.4119829674916486, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0695623552593188, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.885422767956401, enabled: true}
  - id: 117
    best_fitness: 10
    last_improved: 97
    created: 84
    members: [9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9981]
    representative:
      id: 9850
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.15191223406142207, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8151093480593011, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4198801518421358, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5982384943176537, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.41155612177610945, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9969645528587288, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3688161814441122, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.992459998982107, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8986297146149211, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7493722332101818, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 4.123893126520753, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.5236884140260476, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.517170723285968, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2766411376436667, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4594888613467871, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.430699594471513, enabled: true}
  - id: 118
    best_fitness: 10
    last_improved: 85
    created: 85
    members: [9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979]
    representative:
      id: 9871
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3770795735936214, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5481247325701832, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7965592637273131, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.26285138468783, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.0445849875164797, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.9627181192834793, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1225173381784601, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.15409512463838348, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0043770899285644, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7448574505092624, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3830136850643981, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9619544141867182, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7605737741743113, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.35206380840518486, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.513105295460063, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.9821737627256681, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2826068397584081, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.823593959919197, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1889474892390388, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.1835965645529111, enabled: true}
  - id: 127
    best_fitness: 8.674505827156484
    last_improved: 92
    created: 92
    members: [9980, 9982, 9983, 9984]
    representative:
      id: 9857
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.011245722476131897, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6652713732397553, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.49421157452475295, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.8728618370000032, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1077895819031283, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7049880814129382, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.0546560904458415, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2802980012664249, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.821654923266716, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4292925232417226, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8986297146149211, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6438283880821554, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.222866280082298, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.1744146894750913, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8522767932670077, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7412696971628765, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.39995842820226546, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5100084172900898, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4594888613467871, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.38448487441242624, enabled: true}
  - id: 129
    best_fitness: 6.659229223754214
    last_improved: 93
    created: 93
    members: [9985, 9986, 9987, 9988, 9989, 9990, 9991]
    representative:
      id: 9885
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.8545962755733685, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3505919325477824, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7185705953964419, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.423894637192366, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7288668405688119, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2708443747389483, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 5.134239581276317, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.05504685273392995, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.34767463031280654, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8028203424785956, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.08767240992335712, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.32452808898023555, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5762338815795196, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6376237456137213, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2514125871225938, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1279862976264434, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5821796151748909, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9190422816799176, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2423861419750826, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2865083662728011, enabled: true}
  - id: 135
    best_fitness: 9.958475491901053
    last_improved: 97
    created: 96
    members: [9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9891
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5761750288729012, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7537796847740218, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.03584777288437711, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5311466424148805, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2938946690389925, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4251059985448078, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.0695548983630796, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1717446574131591, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9433713159889553, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.812840473507582, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7075778655811722, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6946193569250814, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.2354528671766003, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.481983847264668, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.033631621424343, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5083204024186002, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6443943341063576, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8537827429729826, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2880450086532371, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.34559910410347316, enabled: true}
  - id: 136
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9909]
    representative:
      id: 9909
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5888304748202615, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5593404596326803, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5551304510483992, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.0680003210798645, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0240142889184503, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2223374054225376, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.23138244676873299, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7821428872262197, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4330289308580741, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2560104903872018, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5829751131793053, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1589312307071753, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.625331196224779, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9586333171456893, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.412040358428661, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4726635532055914, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.12082893566283014, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3549133265430287, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.207855753953769, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4719245290004317, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 452
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2574718925832882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5797194977197566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4427961730338865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1809676978508579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3565108937940673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9643242269119187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.662320294679372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2869341501241265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2912978738983618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16679761347380634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9788929753373944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7302152774520079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2519995266495721, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2052641252226418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20308856347451598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9425956884730777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8573026942751829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8039487083798607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5741482709666834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6364610746918191, enabled: true}
history:
  - [0, 8.002244892333254, 0.08002244892333253, 0.79621331365222, 0, 39, 2, 6, 20, 0]
  - [1, 8.491319054957906, 0.3709943931634136, 1.3608076642846472, 0, 176, 5, 6, 20, 0]
  - [2, 8.491319054957906, 0.5915471348790564, 1.4825179500401728, 0, 200, 5, 6, 20, 0]
  - [3, 9.999010248209238, 1.162662469753175, 2.032683356067778, 0, 360, 4, 6, 20, 0]
  - [4, 10, 2.2446429515975326, 2.873300745155462, 0, 452, 4, 6, 20, 0]
  - [5, 10, 2.2993411439520526, 3.2105626751752574, 0, 509, 5, 6, 20, 0]
  - [6, 10, 2.4032077016640794, 3.210283185759484, 0, 600, 8, 6, 20, 0]
  - [7, 10, 2.7549799270031166, 3.2527969322414796, 0, 700, 6, 6, 20, 0]
  - [8, 10, 2.8884476014979, 3.4271606289997076, 0, 800, 5, 6, 20, 0]
  - [9, 10, 3.0554858930887616, 3.599476099959621, 0, 900, 7, 6, 20.01, 0.01]
  - [10, 10, 2.3968901493281836, 3.4611241625271574, 0, 1000, 8, 6, 20.04, 0.03]
  - [11, 10, 2.52067378826403, 3.097500836993405, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 3.4020024002088234, 3.556443391175124, 0, 1200, 8, 6, 20, 0]
  - [13, 10, 3.2141006659780977, 3.6410917343092466, 0, 1300, 10, 6, 20, 0]
  - [14, 10, 3.52709084463611, 3.867993193685495, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 3.017044683779044, 3.3910885842069582, 0, 1500, 9, 6, 20, 0]
  - [16, 10, 3.0424975634202327, 3.406575745192457, 0, 1600, 11, 6, 20, 0]
  - [17, 10, 3.5712640628274124, 3.5554801675220986, 0, 1700, 10, 6, 20, 0]
  - [18, 10, 3.4841115026007436, 3.7314094153419237, 0, 1800, 11, 6, 20, 0]
  - [19, 10, 3.5961332687048913, 3.7084635475075225, 0, 1900, 11, 6, 20, 0]
  - [20, 10, 3.287999761012779, 3.6540217947844855, 0, 2000, 11, 6, 20, 0]
  - [21, 10, 3.6482540807553363, 3.5532173370719686, 0, 2100, 11, 6, 20, 0]
  - [22, 10, 3.128124756413696, 3.2074697632132305, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 2.979601190583083, 3.0209741711636973, 0, 2300, 9, 6, 20, 0]
  - [24, 10, 3.2460476539785605, 3.6283066828948587, 0, 2400, 7, 6, 20.01, 0.01]
  - [25, 10, 3.0063243385174645, 3.5539187859155277, 0, 2500, 5, 6, 20, 0]
  - [26, 10, 2.6439088973300158, 3.0342415595934287, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 2.3559535461951877, 3.117918826741118, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 2.347784646785054, 3.066617730142707, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 2.871877252557053, 3.154021704415919, 0, 2900, 6, 6, 20, 0]
  - [30, 10, 1.9568825307214428, 2.7936939132923633, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 2.516363472442273, 3.1411441376837264, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 2.7284696548841065, 3.3174164940736186, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 2.309809926650942, 3.153197265916099, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 2.6557203743337694, 3.256811350455576, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 2.7993297617876975, 3.342454273920809, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 2.3483017294753648, 3.269420066671649, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 3.3652859459535605, 3.5923929923601325, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 2.4999790379977025, 3.167729174354413, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 2.8831580103425574, 3.469163284162646, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 2.9941749653569563, 3.3230100564360816, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 3.0011340629364742, 3.4616514103065286, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 3.1749104227471507, 3.3816408324089307, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 2.679552346147501, 3.2397864074626863, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 3.148813043246313, 3.3577897923210993, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 3.1790357987491267, 3.2679305182276126, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 3.1449918712675315, 3.2940589063541097, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 3.017410195487682, 3.30046711983506, 0, 4700, 6, 6, 20, 0]
  - [48, 10, 2.428695764949786, 3.0494630313567197, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 2.266094418243901, 2.800059820071104, 0, 4900, 7, 6, 20, 0]
  - [50, 10, 2.5649170224106888, 3.0212670621575772, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 2.5088571597510887, 2.9110735721839878, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 2.3050600273265367, 2.71678042974716, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 3.3321836508020475, 3.2908594240293008, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 3.023743112389376, 3.1997780165755727, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 3.034885292461647, 3.247271790149057, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 3.2422806727672486, 3.3902884589267215, 0, 5600, 8, 6, 20, 0]
  - [57, 10, 2.7113742268484464, 3.1054870873726066, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 3.1818484691666757, 3.185155981974262, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 3.2531502480584775, 3.2802866160926865, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 2.975778070452979, 3.0909240086963083, 0, 6000, 3, 6, 20, 0]
  - [61, 10, 2.6370472896929806, 3.0072137105067287, 0, 6100, 3, 6, 20, 0]
  - [62, 10, 2.275550942658441, 2.8895812185881407, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 2.4124289455331978, 2.695980602978732, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 2.565826524647034, 2.833988945791173, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 3.0956950694231664, 2.924894064754068, 0, 6500, 9, 6, 20, 0]
  - [66, 10, 2.810635181749123, 2.66514108386745, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 3.2669138739004455, 3.1219223702060557, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.7198933109824206, 3.2076743830517374, 0, 6800, 6, 6, 20, 0]
  - [69, 10, 2.4654827062269744, 2.8350878743755104, 0, 6900, 6, 6, 20, 0]
  - [70, 10, 2.1780126210317774, 2.7148987329981953, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 2.5975054476443247, 3.1391222251204467, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 2.374481884070711, 2.8338840904692013, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 3.0762275086244557, 2.9534080432550516, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 3.0149895171838508, 3.114762314880996, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 3.198199839294483, 3.3476071759120205, 0, 7500, 9, 6, 20, 0]
  - [76, 10, 3.073493521386681, 3.3252178813808437, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 2.2893709045751036, 2.878485933250395, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 3.0839521873849156, 3.1827585499905515, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 3.0282659461538985, 3.002703435257654, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 2.7540664709480325, 3.0161838364166265, 0, 8000, 14, 6, 20, 0]
  - [81, 10, 2.739252096261494, 2.96006938447319, 0, 8107, 15, 6, 20, 0]
  - [82, 10, 3.1502048876519897, 3.1676150513550176, 0, 8200, 16, 6, 20, 0]
  - [83, 10, 2.902469365816359, 2.696847018754706, 0, 8308, 12, 6, 20, 0]
  - [84, 10, 2.6329663195544457, 2.695471566042156, 0, 8400, 12, 6, 20, 0]
  - [85, 10, 2.60981856065308, 3.173339273062819, 0, 8500, 12, 6, 20, 0]
  - [86, 10, 3.0623811240969623, 3.041630708028896, 0, 8600, 15, 6, 20, 0]
  - [87, 10, 3.0658105664965714, 2.9830764612264518, 0, 8700, 13, 6, 20, 0]
  - [88, 10, 3.4000730444004676, 3.1779311161640527, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 3.1585585777848264, 3.1543424108637654, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 3.2972589255756293, 3.168028121713055, 0, 9000, 12, 6, 20, 0]
  - [91, 10, 2.9383451310342807, 3.386188880302102, 0, 9100, 11, 6, 20, 0]
  - [92, 10, 3.1142654762136606, 3.3165296851025143, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 3.326213789342845, 3.528898926203919, 0, 9300, 13, 6, 20, 0]
  - [94, 10, 2.881453936469924, 3.406122390858555, 0, 9400, 15, 6, 20, 0]
  - [95, 10, 3.299596917158377, 2.9428258198283435, 0, 9514, 11, 6, 20, 0]
  - [96, 10, 3.0003889549356306, 3.195878308059573, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 3.5464059729276665, 3.429965178316256, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 2.832390926545015, 3.2292199324495208, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 7cd963ce82ad562a
