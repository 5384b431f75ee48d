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

rng: 12645786930736292747 1304167216660151137 17324977972912531953 6000665115573332487 17458956300363780470 14211473896295532508 17054721037452828371 1425621087763280669 17825911918453972733 14579763065282474755 1457914779327320254 15846138585664511744 8629325951658381267 18089491325828822285 12055654827802487820 14939486623523934756 3325751250015214433 13857789685156504544 1329655044973339592 10461568670660656591 15335682965454624812 13419306795013083743 10800203464372798863 4380973734094291368 10211349459776966597 16515337102382896843 11428767099533778986 15740343513653542214 11891239240441848162 16403562880636187721 2426904923097439178 1152173650453330010 9861387653658038361 931984239141133417 8394701136371324225 12808181608196354476 2164863891144498037 5241279196506353186 15249387342427254252 120458600917813454 16390006191266429111 15154014782647582622 6031013950594162710 2156100494085717601 4026531844085966234 9165112240173652935 12037407252177263408 3610090811131700509 16837573839265887605 5389020992809986263 102688831525524096 3163478091099786691 9065502377103256567 9888453150338193834 927856126561637698 16551549517220694247 9119254212057305599 7035871138782364432 4746994174942152829 10793738632127660869 17400678882291459504 1501934498726920385 377424242626709147 4174697585632752618 3678645206226469401 7373181642000980676 9320971825836170069 7752026569560511817 8018010440458821936 15505185798296884104 8895990752330496071 15305221722307182515 5970765118550161111 13148895556619105699 2053628354302501829 17661177584045358607 1585198294091132083 7561303950825537706 7248885096171270213 15465838048653023508 4921432013362481793 13815937432730018443 7007500175635174772 5478355186950019103 13178432820368563618 10079937679047349551 10016738084926232207 15994980355760341324 5348091784688982318 9572995533898112851 11916668086711963691 16612116973665145807 17312882290316588662 12091571430460716507 11326398377823874521 11629347876173876547 13900501875809113767 7594427928687677718 4843662239828038209 7380213947164512154 213509639657712718 10426175994837444112 5255840362109800253 8789048644151701840 3828508056305475150 10552167190024841665 10330824966746514225 3948944943826091346 4778851872012524403 18009239328516565411 10403579221725079424 1530657341017115726 8594150216882067919 10709104867623509089 15135705732153240445 8435847250527553110 14093034549344793126 14429802152786631461 5749785526123336418 7733160081321500370 13468405338900932797 8931282884710773994 5519550811852219001 4964988709590208690 10725482157466348544 9332783468844549508 6533371277608136289 12933704096961342505 1699792590272119234 4709029798746017964 2331766597782341558 9298491737045030532 4797322468546934928 7541955472931082673 12888857562946873433 5996989319256465514 18013477342842383009 15427628779811160806 4556592337397403480 4484288144040509641 12737639047350502371 11682569155655412609 13156633108936840322 16259616111315710434 10319297219982042587 13701763752169679715 437726239268658550 10828970893796192295 16731817419542148644 17479480564878267722 832104879049484526 148942546983016771 12143539133352723020 13114013128661594829 2374758969899493230 5158456054717134774 18144334250243265544 12463199728799183974 8296149570837528619 14590084937466018442 5125451104403631594 11477267445312686888 79222904557227094 2609971530252772708 5567165653503787269 10298809117975820849 606544329451871179 16206360856239958081 12756986131979296783 11737575070855290844 12684752240432765876 17561427119155913535 6505748805564118212 16443473341116756861 7909388494149827884 8884002371634701838 4322402258971956662 10370293462409431709 10619634530334631828 6115475576274649351 3758409663655427384 9827058871194893080 8147451056978827034 12553037804052911529 3461977708031094063 11606982791093530639 10196559724984573026 15087493565405081153 4545979048919468914 810634834232964462 109447959192066105 5278896335983225204 2476879812867783627 11148124471628214566 11839115560717464372 3041812779303892259 819355854092201241 14625158316198674095 16725226271870859562 12964539698805377590 2264933266935471178 14266467408169983434 11436280724480450483 12046826115587746076 12569791319485127339 6200604596134175870 15773264586370054348 4673266692146246910 16226207540596473135 17664439864907152561 374786537496538835 862696161839114301 6375056395819440451 981278979492715357 16354497101473934214 15552734778065450603 11778948068503141281 17794135177588280365 990149709684151484 10082128125427238281 6689147835733289161 6936342002208634209 13570265010613269346 9556493911084881186 14640708341279468930 11096610267416263392 1267687320558259480 9131147485126966602 3386886495258794280 2843335394757873984 11012762006144078649 7033525958743457588 4073655169554586662 3050392224169322555 16813933442565665307 12587680616690419384 11140046215423878170 16190950913044110092 12234064923748714556 17769939279230397459 5873863557941138106 1570122260567269069 14532151387062943473 10501736789284534483 15100326268408889516 1521753225535669874 6445542952131070766 15799387722765827500 15443924560390117077 16266046908591699158 17069062907455390598 16201886582066344151 1223739077119498673 14291495505574278223 3751379257761968148 9994954920564415427 14805063578508906535 7121900948900848889 15448361084031980286 9032991757249589990 11716193316483366989 16341908007080933367 6313991547517846199 16882656854685707723 16507471171311667947 17877207870854350803 9844146416641817989 1302878695510399597 3793464990811961558 16236154500942640720 17703347077443457132 11793323689687484884 18236371343982120194 10821723958050714645 8023645431423102488 14159520100029454732 7986620337397126242 12037549242407210156 8251070587569831947 18136735845450741715 10932841602967624854 6173479954634121650 16552510779806891882 4342685119141132691 10298894100156942327 5383085462439388217 14835140992492047399 12773614506620042905 16374207093615310836 4082715450920475656 14474478981040372550 7251943729611656585 2284380758302282291 1092600393470581847 10669365808696122760 16633964456776482375 13347989465386551735 13831965816833410807 10008395280739608905 13571364709254740914 2710691853276150746 13084513815206208602 17595152564467171138 17323742620389317630 6506653221148035569 2832072560927567454 1755344391258183407 12362223684883312680 7872304371463752172 8695232437387134800 6744662687666510052 11731681347778813850 287
next_genome_id: 10100
next_species_id: 110
threshold: 3.6000000000000014
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 13, 22], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 10, 16], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21], [13, 6, 23]]
  splits: [[0, 6, 9], [1, 5, 7], [1, 6, 13], [2, 5, 8], [3, 5, 12], [3, 6, 10], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.747469346550193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34733651673142535, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13633395004448584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5350761830632507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7021666147061736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4373488866399797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1949682330303482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1605738357953328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.546422997079514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3908827846341631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.527982791800169, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9737005228418634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1949682330303482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.896222728677558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.915351434345709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8844604546149619, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09650803060682749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1949682330303482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.460664015252413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3908827846341631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8844604546149619, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34822061654443703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.542307127645958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3029464868201726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0431920298028263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34767663555297146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9621748067209368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07511646142831657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43478703258291695, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33855299333965994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949148819602934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3029464868201726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0431920298028263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5205243216398707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9621748067209368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006760194388652663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1217881275051451, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33855299333965994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.542307127645958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1713658739893835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37220947730425946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5996415246399891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9621748067209368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5550884098580322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.409628594635139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4506516784980578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43478703258291695, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11360817148882758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.43705142798692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.088484672439121, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7383102163599456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9309645190074871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25412368461827184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1217881275051451, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11360817148882758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.905604549909073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1949682330303482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17606431211504991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.915351434345709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8844604546149619, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3029464868201726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5205243216398707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8619862837883198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4987111526421265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1217881275051451, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.542307127645958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.747469346550193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20148705506495107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6937099653588916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1407615625605785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4506516784980578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43478703258291695, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33855299333965994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.542307127645958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3029464868201726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34767663555297146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9621748067209368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.77417854049933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5800122840392813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43478703258291695, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15106284888340357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.747469346550193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0431920298028263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24136484819479792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3302451957672907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3101355536798012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3747204201278455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34733651673142535, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04940373424143249, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9966352927006437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.085596982955032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5730385402330178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08108700426817367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.915351434345709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34733651673142535, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6357925292991402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3807429988619083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.747469346550193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.002831599250041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3622937981763672, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7120056092899788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34733651673142535, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5450532030589996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2208847084799794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0431920298028263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5205243216398707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1383605629233928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34733651673142535, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07084605762696863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.634684644396763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3107982958486253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.169610786044927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.460664015252413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.626706114106341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6681562862094315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8844604546149619, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13633395004448584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.747469346550193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0431920298028263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8195749144801718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2491822069517637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1217881275051451, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33855299333965994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9814761069257194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3029464868201726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.646225842917264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34767663555297146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4506516784980578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43478703258291695, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1570377748087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3695060341812168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34733651673142535, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656135748949577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.334717109491093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7184897916638382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9621748067209368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4987111526421265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.212093699578023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6203053370274259, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33855299333965994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.542307127645958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.454187434877581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34767663555297146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9621748067209368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4987111526421265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26289785079651673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1217881275051451, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.541916457188355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.747469346550193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39519342895804166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267824567272045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34733651673142535, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11360817148882758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.747469346550193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5023156413708696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22063060604452994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.915351434345709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3908827846341631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8844604546149619, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11360817148882758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.953843025702772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.460664015252413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.915351434345709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3908827846341631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34733651673142535, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1679584950986723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2213140570123295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12236452589444727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8443252353119299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.383688348816656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9885263397932125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16078110360643838, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6252309575795967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2213140570123295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12236452589444727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8443252353119299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3308439112760339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7288140360247892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0566827612668548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16078110360643838, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8245773774752143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.02807359399992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12236452589444727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4391917175369536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.928686767745349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.347239925257437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7288140360247892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04305607967097985, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.188081120234477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5166021156754415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.60098655560844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.469086660459828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6738336057566747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4689056873594812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.994733733547316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6663396469757507, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04235295899828684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.544308713578233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3525218159995163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1817097530832923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1388943983740214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0292763706729575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4689056873594812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4978086800640344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2049255990662955, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04235295899828684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.43740436120532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2213140570123295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12236452589444727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8683179019104662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39801613601622576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7288140360247892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4035222437958905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2049255990662955, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0827949038326401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.056289138233027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.357585088585659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24256557674012125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8443252353119299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.461116627183384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.383688348816656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9885263397932125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5147779545361293, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9521775542768922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6080062400478066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3851081172872888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8197842514072272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8443252353119299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11796911536563481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9276945610179848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2279214927751057, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04235295899828684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.544308713578233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2213140570123295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8197842514072272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8443252353119299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11796911536563481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4689056873594812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3905945569032794, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7011103070038622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2213140570123295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12236452589444727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8443252353119299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.383688348816656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4689056873594812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9212368080596952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16078110360643838, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1148100400802407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.513760240318216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3851081172872888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7572489976941873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8443252353119299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11796911536563481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.3597869482097185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0851802862891582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16078110360643838, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.086230425723114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5166021156754415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6528459458186028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.469086660459828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0292763706729575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4689056873594812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4927104374303117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9970940911834605, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9870402032392513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.086230425723114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3851081172872888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6528459458186028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8443252353119299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11796911536563481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8692934203050946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1735749638129094, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6080062400478066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3851081172872888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.967876771907783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6735197438577685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11796911536563481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.800773160948757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16078110360643838, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04235295899828684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.086230425723114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2213140570123295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6528459458186028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9917735330236224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.363280422774363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38500270141132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.712331706338429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4978086800640344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1735749638129094, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04235295899828684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.594649760325361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2213140570123295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6528459458186028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.525219792138901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4488809535574747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7288140360247892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16078110360643838, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6252309575795967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5166021156754415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6528459458186028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8969896723245545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24578334799346802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7288140360247892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8181763611399114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16078110360643838, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6080062400478066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3851081172872888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1382024046970326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4652958250816397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0292763706729575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.01129622724889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4978086800640344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16078110360643838, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04235295899828684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1679584950986723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2213140570123295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6554104162838706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.763877227364207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.383688348816656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9885263397932125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2452251157878846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7875775264280833, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.926990623977463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1679584950986723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08173029081694372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12236452589444727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7137963997295251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3976249489594976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9885263397932125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9212368080596952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6561663708859915, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606964045785106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7689068879188437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2213140570123295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18323175927371907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.153258475263107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39801613601622576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9576167527432067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16078110360643838, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6252309575795967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3851081172872888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8197842514072272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8616604066502939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39801613601622576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9885263397932125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36746554193875697, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7619452381620615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48181043908458276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5640231081390573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0780532005514558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5843239987535462, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7619452381620615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48181043908458276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2704078308589539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0780532005514558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0976461533563455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2996806317533356, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026515191832066173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7619452381620615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.570191396489212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0190525616712096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17980328068010554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45731088918163565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3069269826285534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5737305825299135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4302308564120281, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11762047067527401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.494139706085522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18946305424591436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3189161078858356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7619452381620615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48181043908458276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5640231081390573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6569672862176934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29459042758116494, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04930434405670048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.570191396489212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6537387923219768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18946305424591436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4790587838060343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.120238524801238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7619452381620615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8035305672568565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.463114937100385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8035305672568565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6569672862176934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47676415700583186, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.960843278537117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48181043908458276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9431691934017568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3603719374213754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2967751481758132, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27160625707847075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.105692505492781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8391894510907929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13844055981864994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.334317887146363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.111605404634551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11762047067527401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.570191396489212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9468224903050462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18946305424591436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.120238524801238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7651611835094292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030101986269546632, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.494139706085522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13844055981864994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.535976529880527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7619452381620615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48181043908458276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5640231081390573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0780532005514558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5843239987535462, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0788871202077055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14245601693252286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.881434472867858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7619452381620615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1597870939492987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4204074145925806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47049908476826907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0408640423082582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.89514671375051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5843239987535462, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11762047067527401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.570191396489212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6405016299530453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.164794637554629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6276047799375213, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.494139706085522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8391894510907929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30611572270577636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9993475900128626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.388328054249054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5843239987535462, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.059873487094798505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.631779626120678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.747469346550193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5279192275997773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3033559129541703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.89514671375051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30516088006179043, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.059873487094798505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8039885585131876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.619866508600615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1290845190712016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13844055981864994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0408640423082582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.89514671375051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7619452381620615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48181043908458276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45782718186484683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0408640423082582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.551568903125904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.89514671375051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436999013681027, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4287936229269043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7619452381620615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48181043908458276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5640231081390573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0780532005514558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6569672862176934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5843239987535462, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2717827984197736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.494139706085522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5640231081390573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35783510737627056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20690950323791713, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6976498517498122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.770028809386223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8035305672568565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8391894510907929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13844055981864994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.475743701355288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6569672862176934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7919100273430193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1457671465143127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.458492449550022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48181043908458276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5640231081390573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.023987722073792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7932121896520914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8055256119054605, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.957313064318668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1097191739877446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.365037956987956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13077375954155035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.055039860092664705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8519123882329014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4768547843328455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15539744475682993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.957313064318668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2128734494303244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0727514313280051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.577553531875956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8519123882329014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.490677409509581, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09474385167469596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5752026212403294, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1889756253157222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8519123882329014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4768547843328455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.136416413086169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.306942923428497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4341346797292578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.842149523216143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7414908644268805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21122567703451017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8519123882329014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4768547843328455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.504055436859967, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4893497363807686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2107632400902062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8519123882329014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4768547843328455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.082639605952578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8105005851451149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0020249759278403, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2976771713251476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.508872128241516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1097191739877446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.395982480375057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.365037956987956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0766316109030174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911867624929503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6415563716133006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7414908644268805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.957313064318668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1097191739877446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2742246818498306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.365037956987956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6925728017142643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3070553520761904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.622831412850892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8971097919726083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4768547843328455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.2159018803278725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34181748798984296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.16105703144224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8779454919800944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4768547843328455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01775723566042775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.307819106193796, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.14879308299165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8519123882329014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8294461881851521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2728077785505203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4768547843328455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.051221069740578745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8519123882329014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5431413300936299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1577965622472265, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.957313064318668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1097191739877446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6362284901133166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21523776611475695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.365037956987956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7153749422699234, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.408697418771748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1097191739877446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5838896199467672, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0134212768600888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438527238467028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7414908644268805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.098054668984887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2008042549658968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6651338967820243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9923914244730392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.913316110086115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7414908644268805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1570230734939033, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.8908530576013565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0027079518121445184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.8908530576013565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5015693618171622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0027079518121445184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2027811222819629, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.908222254538544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6591050131917016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8492914261558211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1654416571569137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2450418926259692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3357214960812307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4149493370949302, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31874034383384464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.8908530576013565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0027079518121445184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03207864205110322, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8492914261558211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.141381611622797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0027079518121445184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3357214960812307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.21211840351029, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9325105401890883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.8908530576013565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6065213418660803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0027079518121445184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5757375284476058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6591050131917016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8180855092029358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4831873546801386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7735893336777941, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.013305238901359935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.244608584714447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3357214960812307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.024437124587463444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3837129523288985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.022148950884481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.8908530576013565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0027079518121445184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.897003060432307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6591050131917016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8492914261558211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1654416571569137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7735893336777941, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3357214960812307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23998060353941597, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.672025990288065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.8908530576013565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5188766097900139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1927586263338028, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6591050131917016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0938253006771751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.313262316229126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0027079518121445184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.801536736879523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8860853639459718, enabled: true}
species:
  - id: 17
    best_fitness: 10
    last_improved: 24
    created: 19
    members: [10000, 10001, 10002, 10003, 10004, 10006, 10007, 10008, 10009, 10010, 10011, 10013, 10016, 10017, 10018, 10019, 10021, 10022, 10024, 10026, 10027, 10033, 10041, 10047, 10048, 10051, 10053, 10055, 10059, 10061, 10066, 10067, 10068, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088]
    representative:
      id: 9964
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.18578478214529537, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.579729947096874, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.40900696238392, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5402543847750148, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5943382919305347, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.644719304866475, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.13926674608979117, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.504790849912368, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2536262409294877, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7161374384672374, enabled: true}
  - id: 99
    best_fitness: 10
    last_improved: 95
    created: 95
    members: [10025, 10028, 10029, 10030, 10031, 10034, 10036, 10037, 10039, 10040, 10042, 10043, 10044, 10045]
    representative:
      id: 9932
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.23594698601800784, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.882171803268055, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6563086370157705, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6528459458186028, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8443252353119299, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.0292763706729575, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.4689056873594812, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1275283932252522, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5376668494786694, enabled: true}
  - id: 102
    best_fitness: 10
    last_improved: 99
    created: 97
    members: [10005, 10012, 10014, 10015, 10020, 10023, 10049, 10050, 10052, 10054, 10056, 10057, 10058, 10060, 10062, 10063, 10064, 10065, 10069, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9979
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3368283658761101, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2160784688039872, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6496911495862676, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.8035305672568565, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8687546568054083, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.0463454004277295, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0520090504464839, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 5.00873838992843, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8386226094277074, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.10269928148049279, enabled: true}
  - id: 109
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10032, 10035, 10038, 10046]
    representative:
      id: 10032
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9521775542768922, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.6080062400478066, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3851081172872888, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8197842514072272, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8443252353119299, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.7267101353045313, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11796911536563481, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.9276945610179848, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9666651258249689, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2279214927751057, enabled: true}
champion:
  fitness: 10
  generation: 6
  genome:
    id: 648
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0764006092604163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2884267972848729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137196500752178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7213784014587041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9691404039625525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9967964428513251, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4442157892510243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.265245360211335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2306469681881041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47736365877486353, enabled: true}
history:
  - [0, 8.054291726415766, 0.15616503413195326, 0.9670127131179759, 0, 39, 1, 5.7, 10, 0]
  - [1, 9.741759195869198, 0.41274039202000906, 1.511564803278685, 0, 138, 1, 5.4, 10, 0]
  - [2, 9.741759195869198, 0.3687434970818218, 1.478198599142162, 0, 200, 1, 5.1000000000000005, 10, 0]
  - [3, 9.741759195869198, 0.858466111325479, 1.7582949297542068, 0, 300, 2, 4.800000000000001, 10, 0]
  - [4, 9.899939938728785, 1.5050810435292823, 2.2303917573036434, 0, 469, 2, 4.500000000000001, 10, 0]
  - [5, 9.899939938728785, 1.9265968231122201, 2.3099600370035676, 0, 500, 5, 4.500000000000001, 10, 0]
  - [6, 10, 2.035196611316863, 2.336538993545182, 0, 648, 4, 4.200000000000001, 10, 0]
  - [7, 10, 2.7800886620919227, 3.2304579865817824, 0, 700, 4, 3.9000000000000012, 10.01, 0.01]
  - [8, 10, 3.1627566484162717, 3.52057546930853, 0, 800, 4, 3.6000000000000014, 10, 0]
  - [9, 10, 2.8557190378147017, 3.0237675653290634, 0, 900, 4, 3.3000000000000016, 10, 0]
  - [10, 10, 3.2275062202355436, 3.3872396770643225, 0, 1000, 8, 3.6000000000000014, 10, 0]
  - [11, 10, 2.5696707229896263, 3.1047804284351384, 0, 1100, 7, 3.9000000000000012, 10, 0]
  - [12, 10, 2.3589856127771247, 2.983116825727706, 0, 1200, 6, 4.200000000000001, 10, 0]
  - [13, 10, 2.401113037316374, 3.036394665038953, 0, 1300, 6, 4.500000000000001, 10, 0]
  - [14, 10, 2.8642362526488756, 3.1271029260082486, 0, 1400, 5, 4.500000000000001, 10, 0]
  - [15, 10, 3.0711045028013793, 3.458781030390699, 0, 1500, 5, 4.500000000000001, 10, 0]
  - [16, 10, 2.9700253714621425, 3.1650817978150902, 0, 1600, 6, 4.800000000000001, 10, 0]
  - [17, 10, 2.780356419994746, 2.9507137281683153, 0, 1700, 6, 5.1000000000000005, 10, 0]
  - [18, 10, 2.767344075132159, 3.228442451735008, 0, 1800, 3, 4.800000000000001, 10, 0]
  - [19, 10, 2.666836579320334, 3.0754311018522515, 0, 1900, 4, 4.500000000000001, 10, 0]
  - [20, 10, 2.509387225771376, 3.104790323981443, 0, 2000, 5, 4.500000000000001, 10, 0]
  - [21, 10, 2.630724342854593, 3.1317384847667245, 0, 2100, 5, 4.500000000000001, 10, 0]
  - [22, 10, 2.651712232661348, 3.0011074278167613, 0, 2200, 4, 4.200000000000001, 10, 0]
  - [23, 10, 3.4913724326774234, 3.6571781090433495, 0, 2300, 5, 4.200000000000001, 10, 0]
  - [24, 10, 2.964026847957391, 3.318615358326245, 0, 2400, 4, 3.9000000000000012, 10, 0]
  - [25, 10, 3.027789993026511, 3.439207490313853, 0, 2500, 5, 3.9000000000000012, 10, 0]
  - [26, 10, 3.0846607649681057, 3.3194316838939995, 0, 2600, 5, 3.9000000000000012, 10, 0]
  - [27, 10, 3.5635282581149026, 3.5035144509461893, 0, 2700, 4, 3.6000000000000014, 10, 0]
  - [28, 10, 3.5461614665520624, 3.4510887004635187, 0, 2800, 7, 3.9000000000000012, 10, 0]
  - [29, 10, 3.3842612876683087, 3.6608735346074415, 0, 2900, 6, 4.200000000000001, 10, 0]
  - [30, 10, 3.5362936650689436, 3.6815843723699673, 0, 3000, 6, 4.500000000000001, 10, 0]
  - [31, 10, 3.104152939124279, 3.4580836507217474, 0, 3100, 8, 4.800000000000001, 10, 0]
  - [32, 10, 3.519672845360046, 3.7871718294539125, 0, 3200, 7, 5.1000000000000005, 10, 0]
  - [33, 10, 2.8328610098717486, 3.456273512485161, 0, 3300, 7, 5.4, 10, 0]
  - [34, 10, 3.4980307866141533, 3.8611400413214607, 0, 3400, 7, 5.7, 10, 0]
  - [35, 10, 3.8335339004455515, 3.6427792611947605, 0, 3500, 4, 5.4, 10, 0]
  - [36, 10, 3.5846646137528593, 3.6598818327062808, 0, 3600, 7, 5.7, 10, 0]
  - [37, 10, 4.481485203193384, 4.110524042825179, 0, 3700, 5, 5.7, 10, 0]
  - [38, 10, 3.4232878424764746, 3.5585391051622297, 0, 3800, 4, 5.4, 10, 0]
  - [39, 10, 3.350635346545929, 3.755542666740725, 0, 3900, 4, 5.1000000000000005, 10, 0]
  - [40, 10, 4.881919089087253, 3.966046201517175, 0, 4000, 5, 5.1000000000000005, 10, 0]
  - [41, 10, 4.222626041013662, 3.899294669404707, 0, 4100, 3, 4.800000000000001, 10, 0]
  - [42, 10, 3.6430079975433585, 3.586645963800514, 0, 4200, 2, 4.500000000000001, 10, 0]
  - [43, 10, 3.915536242616471, 3.6585677646922097, 0, 4300, 2, 4.200000000000001, 10, 0]
  - [44, 10, 3.1357727326943383, 3.3257539740323425, 0, 4400, 2, 3.9000000000000012, 10, 0]
  - [45, 10, 3.5572577752763546, 3.4714571972110444, 0, 4500, 5, 3.9000000000000012, 10, 0]
  - [46, 10, 2.96498150753604, 3.1681524266787022, 0, 4600, 4, 3.6000000000000014, 10, 0]
  - [47, 10, 2.3872695154141086, 2.9129025406665003, 0, 4700, 5, 3.6000000000000014, 10, 0]
  - [48, 10, 2.648728273578809, 3.106390200703411, 0, 4800, 7, 3.9000000000000012, 10, 0]
  - [49, 10, 3.679478054671812, 3.651712228595481, 0, 4900, 5, 3.9000000000000012, 10, 0]
  - [50, 10, 4.042530928266309, 3.9332125536105615, 0, 5000, 6, 4.200000000000001, 10, 0]
  - [51, 10, 3.395508386377229, 3.820698135908856, 0, 5100, 5, 4.200000000000001, 10, 0]
  - [52, 10, 2.856842312243519, 3.4943301401477034, 0, 5200, 4, 3.9000000000000012, 10, 0]
  - [53, 10, 3.4175027880569013, 3.6807630774315068, 0, 5300, 5, 3.9000000000000012, 10, 0]
  - [54, 10, 3.897048597645499, 3.7581490579260137, 0, 5400, 6, 4.200000000000001, 10, 0]
  - [55, 10, 3.869250182091621, 3.6899749669120214, 0, 5500, 5, 4.200000000000001, 10, 0]
  - [56, 10, 3.0494537536890918, 3.6610844007621695, 0, 5600, 6, 4.500000000000001, 10, 0]
  - [57, 10, 3.241955518053438, 3.372281677149532, 0, 5700, 4, 4.200000000000001, 10, 0]
  - [58, 10, 3.356344872325486, 3.909092957475914, 0, 5800, 4, 3.9000000000000012, 10, 0]
  - [59, 10, 3.234246616290181, 3.6627143589749362, 0, 5900, 5, 3.9000000000000012, 10.01, 0.01]
  - [60, 10, 3.121656187279161, 3.7949621129053654, 0, 6000, 5, 3.9000000000000012, 10.01, 0.01]
  - [61, 10, 2.708163622194026, 3.535520491058713, 0, 6100, 7, 4.200000000000001, 10.01, 0.01]
  - [62, 10, 3.9837931519749405, 4.1958518603986095, 0, 6200, 4, 3.9000000000000012, 10, 0]
  - [63, 10, 3.853650668429968, 4.090847070760456, 0, 6300, 4, 3.6000000000000014, 10, 0]
  - [64, 10, 5.2416866750009214, 4.4407748097465, 0, 6400, 6, 3.9000000000000012, 10, 0]
  - [65, 10, 4.107954756652257, 4.181181855238816, 0, 6500, 5, 3.9000000000000012, 10, 0]
  - [66, 10, 4.640001566047048, 4.364075024967533, 0, 6600, 6, 4.200000000000001, 10, 0]
  - [67, 10, 4.272908546360207, 4.336320403379156, 0, 6700, 2, 3.9000000000000012, 10, 0]
  - [68, 10, 4.950202554746946, 4.488597090839378, 0, 6800, 4, 3.6000000000000014, 10.01, 0.01]
  - [69, 10, 5.177408898228935, 4.516987511685764, 0, 6900, 3, 3.3000000000000016, 10, 0]
  - [70, 10, 3.3831749887381686, 4.15382945993046, 0, 7000, 9, 3.6000000000000014, 10, 0]
  - [71, 10, 4.788546045873349, 4.416615733104644, 0, 7100, 7, 3.9000000000000012, 10, 0]
  - [72, 10, 4.8945153483873405, 4.05795075774839, 0, 7200, 6, 4.200000000000001, 10, 0]
  - [73, 10, 3.777892352224766, 4.191229363130346, 0, 7300, 6, 4.500000000000001, 10, 0]
  - [74, 10, 4.432147718081118, 4.237955153636953, 0, 7400, 6, 4.800000000000001, 10, 0]
  - [75, 10, 3.148166186235083, 3.752007569327793, 0, 7500, 4, 4.500000000000001, 10, 0]
  - [76, 10, 3.613181321408477, 4.186076783142622, 0, 7600, 4, 4.200000000000001, 10, 0]
  - [77, 10, 2.968492916177644, 3.900128482029016, 0, 7700, 7, 4.500000000000001, 10, 0]
  - [78, 10, 4.00918143375371, 4.231136189857849, 0, 7800, 5, 4.500000000000001, 10.01, 0.01]
  - [79, 10, 4.420980395056049, 4.5355495085908215, 0, 7900, 6, 4.800000000000001, 10, 0]
  - [80, 10, 4.367787204351224, 4.548750421613034, 0, 8000, 5, 4.800000000000001, 10, 0]
  - [81, 10, 4.289366867336161, 4.511704346507184, 0, 8100, 4, 4.500000000000001, 10, 0]
  - [82, 10, 5.08221501957765, 4.376872608509148, 0, 8200, 2, 4.200000000000001, 10, 0]
  - [83, 10, 4.030822015597726, 4.383796664516918, 0, 8300, 4, 3.9000000000000012, 10.01, 0.01]
  - [84, 10, 4.1915621788691375, 4.450458082428938, 0, 8400, 4, 3.6000000000000014, 10, 0]
  - [85, 10, 4.454729841390141, 4.324257644649331, 0, 8500, 7, 3.9000000000000012, 10, 0]
  - [86, 10, 5.483841169675787, 4.517923448882645, 0, 8600, 6, 4.200000000000001, 10, 0]
  - [87, 10, 5.026260009725286, 4.252733313163002, 0, 8700, 4, 3.9000000000000012, 10, 0]
  - [88, 10, 4.849411066650609, 4.210059737422069, 0, 8800, 5, 3.9000000000000012, 10, 0]
  - [89, 10, 5.231889338701706, 4.530363793043154, 0, 8900, 5, 3.9000000000000012, 10.01, 0.01]
  - [90, 10, 5.761434637146817, 4.245631645288325, 0, 9000, 7, 4.200000000000001, 10, 0]
  - [91, 10, 5.1604291971966925, 4.513912302202101, 0, 9100, 4, 3.9000000000000012, 10, 0]
  - [92, 10, 4.794166893221926, 4.3424020980617355, 0, 9200, 3, 3.6000000000000014, 10.01, 0.01]
  - [93, 10, 4.428359179711338, 4.460312972191935, 0, 9300, 3, 3.3000000000000016, 10, 0]
  - [94, 10, 4.080410187396828, 4.105737618057544, 0, 9400, 5, 3.3000000000000016, 10, 0]
  - [95, 10, 4.188617071860326, 4.372572694884418, 0, 9500, 5, 3.3000000000000016, 10, 0]
  - [96, 10, 4.474333201331901, 4.429240906720501, 0, 9600, 4, 3.0000000000000018, 10, 0]
  - [97, 10, 3.839495081979516, 4.430579116425817, 0, 9700, 11, 3.3000000000000016, 10, 0]
  - [98, 10, 5.23098439074846, 4.364084294917219, 0, 9800, 8, 3.6000000000000014, 10, 0]
  - [99, 10, 5.785108477737829, 4.23342271335472, 0, 9900, 6, 3.9000000000000012, 10, 0]
# checksum 4554efd4911b2721
