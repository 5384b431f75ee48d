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

rng: 15140934188694392628 2517496207450708547 9524850375228453072 11226727972468026353 358000893629000860 10405059433653564138 11103717150724536152 14139266694882720636 3553793092555700247 11915080804907471439 2183143805334647605 2296087646230065785 13908785872596624703 11980422478000089627 9214355402850678753 7375997490657602333 7280898552192468554 8756033215527151284 10701131845761778509 8128457582447410089 16983704297629394480 6478359798134663690 3910986973274049895 2356783981759765124 2672668615003204697 5495419621305507717 17249227450460078660 9077201482845668106 10073505667006599705 9599035642595002018 14532386541883703717 1170454941894241607 599979006338320930 5537554666639472265 18301865868518128476 3940146358058202491 17568609406026624077 6601981289894566096 3211004997873872853 9966591311069589035 7427157845636439997 5906785869530187418 468049519932272617 13541439608668046388 16077263205541061146 15586762949539099739 7232788909087037822 7437103742193762214 4480538637517532657 10699722141637604754 5357175655161081073 18361096742839236849 10846834191004277963 6970128915665227652 8124033356100569702 14707497573123312527 15303093370807774439 15462048948919591154 5658194797008336982 3535955744498617528 14481272088787617763 2323930324483343565 251216446466128256 13012992271588507310 4158206566417985270 1116938569955198297 8161803410963965077 11624043003752351521 17636459889894997402 1918380898201077755 11601285125065656834 9191226446382690310 15166531184518572529 15650438408835935875 2709893858966355864 3510431578359585916 6368112441127488818 13894951950931962012 14541418717293612495 12515697460093374846 13549713975654135575 65255461869189845 17537338641904252227 459899769135730046 6980223789212372620 9819321818101109021 6118609537827886202 9359342652857163312 8553988127528453575 3591145122919841418 6287483069973759382 16702144806452352517 1305331580463905625 1166737773457859856 640320925536376931 16074180745995943290 15227490676225924779 15047141584584700428 16095805038257257290 11135674325236581214 17860907827093889914 12233684621280704828 934637616024782633 4156431598459909840 9989654588439265704 15696973266857638590 6047735264595203625 105770176575077047 17946518446531210734 4077786926052335453 10100093536259211403 3281108394966806752 15832952351249145977 16403156569405808701 7587772695548782724 18031779507991626330 12221206921287852953 7885781498039884518 11649499036924615411 5358812298134534656 1526912621544879228 8257723659988771189 4843081128304811867 1915183125247521037 17482230023819624088 15441465373530386001 14507448991215030821 5700519542654241591 8629294686704325035 12785030657632986060 8994722947305705312 8709683500369982688 2111942908218915898 12107154670232967875 15837772361908056450 11799505064569612453 17522261839040255237 10388025769656289538 5099263117752023623 17365383179938280864 13590419482690454781 2060423562084069748 12447538969095338964 6321999603943493398 17342792215097998565 5754485549503808905 6858240065304996297 10961885981271991658 9957662056298147210 16352080309366261657 3041543144870250568 2246122054403386595 7193495700454811326 7665539607289779627 10623881662464808599 16336156982621658378 5644263876311222903 7509032141169145551 14121788952250911182 4520319576280216582 5197151389954677357 3919359115012473443 11148493924447646183 17846411757343334736 2085390726879397493 11505687620197624083 9458231405048345531 13760105358457668172 12800728170252837073 2119635540128501755 11172711754225602204 3392567081275182726 7936285613019037205 10249662696783371084 13074915874262945800 17525513811460993867 8349834562508983642 15629020361158198691 10600035762009925748 16648822737540673481 15840705025691458605 16409461992231669500 7234250781725989761 5791922135906262150 654400329268050983 16791791177972316404 16838478355991272241 14427097076451583283 2679951031408344656 3705491883375365290 8909501414338845892 1491382200965658673 15876654829903589936 8794625329944647274 9878785864846612739 2897940822950989960 15504247710595373187 3590290047796427255 14455123934724914395 9486123416032879278 11210407513990219961 4665907018867501048 5551190332957164218 11835958483549821620 1479291938332925602 18373995377232738931 6012955916160581084 17783788801073443594 6341530685516267324 13065401073236357829 9995451847663743629 14027793431270924568 11460115590784514273 3465859810849823927 3497847528230771966 3046214767210909358 2978713890410655971 5932431981858414729 4442357263364096241 5274917746649178758 9451181271096454625 16046635467888790669 13979355279033775597 15514489822715674773 131061412591952909 15181532635307951027 16455729989401337563 11229844677877060830 4409390320076266351 7264966339782303833 14238184881903909501 14384253220546697752 731565125530608140 6571022296848615620 12261635775919152783 1770941714819357542 11805517559747150244 13714354966369216812 13042753630750696995 17811946576949294726 1041638301774143035 2931711803017225563 11580834749104382642 17690219663679627165 7795007869641736920 1091601262673057008 3493012592422007377 13891384025344139744 14637524936269371402 5555865550472610435 17956854488356773140 1795410107605729587 7174450625933335212 14903825932449913919 8008268153206957353 6613168825551143752 11569368950753525592 10566170118839006554 15768720151532128529 5919160950451990335 6569934876462021892 16965887168559221264 12973340764887180097 8201044307119179605 12469960513398890786 16373904745644281041 18308241041418502938 2174209414916857016 3311652483027105057 13350871820678064585 10775857634230188532 16891944048778355196 9668632440291472656 7515697282618987752 884224354662302657 7093171710909012138 338824042762083165 12710025455641328201 16560092438524745213 2225487192415031343 3610304378367209656 8221828663290418980 9557011582671366623 6353724322731162164 15958837648072779103 83867921575327560 17118370767576196849 3989332170096603155 18281722026024018057 13950403872792707813 17698878733546108392 3149073816916411283 2129475769287248448 4210543452167675315 5257852827322225306 3305821321522247139 1358833866691956159 14388548145345707468 17892833527117126383 2582600606315333271 4345374688867579408 4981887383613498728 2484846570175062268 13892974029533750494 6185132238446990698 11522010195495434713 18303501184652999018 4625711481208582200 5275210078128464050 4353634946088319028 13680880620624234214 17881928687385279120 12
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
      - {innovation: 0, source: 0, target: 5, weight: -0.31036887797095414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34463189863325794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9809485365826687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30434596586773677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7382014264615753, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.809684168668622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6664139309325905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.583624133345876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4282395753859263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23223868894470168, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7001911979387672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6706620784381547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7675697726969206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.009087608264527924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6045748650925531, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.039920688980894736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9298901309230656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7852290247177456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6815856344572746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5073375897092536, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4445919650901342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4194575252856658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10255080419177909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4980767390782417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6171681387143642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26405604456878495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2979550081360476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5282391782734326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1812292004927738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9074023560153623, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4187665771293596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.912826375237267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19201520684449314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7495599268969813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8492384802333763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1653810614761897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07096553350707735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8422717629353604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6765462519592453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.844552847172884, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7023964751536484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1956190491244043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7634097496985017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49400885106286063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35432978198712806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.768710363365636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49054380831926214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4283512306018391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7572898064090803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26995533458656973, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6371467190367388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2797542416137264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.007726011327168658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.716232423801368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46748089303372486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02236236160615701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06955026967785471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16753271341699727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1194567855006583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44553942669463464, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.06997895114554598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7381270330068332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1185035044297491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6969859434837002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4031419289979916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2281263469531769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5375479203373685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7102923240011871, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13870949183069636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8405116570253048, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.885933566637825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7208931177717748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5757987157572986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6626238344355924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37491863744832243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7620546958863186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8471836079831412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8967796456232144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28926097642621995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7446758666877273, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7067839864820158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8975477882911473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12803592512456108, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8731349014722831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.009314889751021127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14446679670799822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8107932030276963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5524491445385484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0844945070810077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6578016359327716, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.24199937821790107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.68216149904998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23478377439893006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9384643604682581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9644331005751559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6370442282557898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6344288268044944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9931790309032185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18456617434735678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8540130339808432, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.29301147398164473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21371455472372802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13967819813822135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.328554142750491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6085579759812045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17749805334850888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8711911673459121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5146393270948233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6874509291850934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09346404640535977, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3953590318272311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2847584508745564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2459025162640689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9533106012341575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9560641450741418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7898681977604627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39117139650564625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9472531875917576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04388999634286428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04788604299785537, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5199650785703618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8217798278371682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7765757157010509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5920883686946561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028549386406300004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4094780151471187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29350184272864155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3112890351018316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3205941869444915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.865043683965286, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.10719690786826264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10286683310955635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.048003605789904924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9574397207073486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.525123689445828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6504245346505815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.602117300037772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5524997156271945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6575963674858878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08621156311421063, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7746632644115277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07379494243445128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5512307029212575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12960928536135774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6447288992335316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0570739665785267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9897873653870746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025991114221658007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26216640372661226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5099547476991364, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.807508251454037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.510606375821437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19938193765758871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9392777805918597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.028330711059226354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30970081355815005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9991365956351239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6656629383143144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2963733972460756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9689771648999046, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5239399831534883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8295239765846365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1999891081885008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7206842712339825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8050050863778844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1206413116138374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8495074730826626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589759165152794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28254359529749373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7053908428079643, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9293900954541321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35402902340143627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5075691159522904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1828358020679166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5605810639753637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1604127077514852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5882870787673751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13082171089046124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12226936635612273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7911022659691425, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3103165525300171, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.712984180741564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8259155430595309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8043744182125203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6461957783515053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.041577110754764224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14001492686893768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020127064267933203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7129043335136644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14929126761522138, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9928924324521256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5842653829950064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5471139750143132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4848796305456853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5784390016806353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.487158317916091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48864331357320356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35812997796544943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1129662317945388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24097063672556818, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5038758282465088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002045639039032876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.798079827865422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7814321814951375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12176100985026772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9650227148475412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7385513840835127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05957268381475278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5916712779233366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3100559625072723, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.10982414964317999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6252554851016145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5087960949420318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12906928788791427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5875096182615667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47215022740164003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5181718544040474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558238410252323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6158841322474973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34038723490830236, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.26342683734833594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7485631810442683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21831526918559296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9642807087625076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07787628027457605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31337770747328464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8282486826500659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.048827576412420415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5550429999594682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.436287602831148, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8577140409795305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7931881519360371, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5154609342378254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231307286713196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5883166790652867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6034937870795223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5769908491524995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4149585982849848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14851845806449027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15682865896630926, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.05852172487879592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24051500570927753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6238714959228864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3187259655233161, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2416210445102438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3648344618013739, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19621928731270355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.903903628160893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.029260298848767796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42143460520384113, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6840301112517231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7179898871492487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9137019573825018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32594747227320453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10912278879996684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6602626534905944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4607666025211592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.688560248344148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3843883538993744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3377662462903013, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9971629670504285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6237511718940605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8131139866067285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6145541745545939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07816728584415555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8314497144718276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8247180562097483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.028942229393304597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9143097632318169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5214164480183825, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5616435040836314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09200258187709442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9389684810991679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40015029138755187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8638666802729764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7609206759538019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7703438454576559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8331259688392287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8538630261164486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7502290285132429, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3669102422397166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9674013367446122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5791363436548964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8097814130372238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07264043935825248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5827656552181599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8289831813131989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8497379521536239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7966775754622235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1296269122403233, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.37147174350839274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7854705424752366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09957901360296662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2887873488813508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7766165457484617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5541164537561241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.813600193147638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.807764086262537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48252032440195114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27284103475217414, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3619532956899436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9396084958631594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.298439494061181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6606348218639484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9740820794180611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6791814905917377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.641870814662872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3274077998027629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07254491577453859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.136069033532078, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.27129938544461507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8294063245410259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6776513080337268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3634837002411866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5001382335913278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9322676022076464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6228498856230551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1642801661357609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2312885086174603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4193535481330324, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.48818291921096924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.414178253278209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04843797003811412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43978754297496647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48812965079364834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17725887809431917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8202142674358386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20467119632353947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8873979315569882, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16313126849893456, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.24725025318906768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8516649975507298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7107592402981506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6420743636157797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6210170460056259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5209557143775558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8289487994522804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8936271355299414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9354703608599131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8149544215681355, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9375862836393585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8538404646410764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6519286664871664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08559214753274347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5873108060716286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.803849194917909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06203590113916957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9391902916401798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2825918780921839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5460060493332077, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.31362046053439285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45709664639937597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7873827730520799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9451992433085392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12732438816154978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9860988654420257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04493886326465035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6509386156224686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20547866451060592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37492264752311133, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7930226264420637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3037775296579581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6457399598760447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6101450500329049, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5739005805482595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721210988727362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9294114104303861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24038500043965194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8347267953859088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7333275805124928, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.007562487125902129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3336632249910416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8917865726788325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5215270013255866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8697199345196927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6402219813935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9408886766378293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3667576277682847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16580824997091037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.053924013844402596, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.43957565856999614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8258622503210407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8522862266923339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9757088009578121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6631626580294885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4725200005568182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2771821913106587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21043118189247667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7952817499488039, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04301622123594151, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6198928183516585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13709287199392373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33396767797659677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11480909465595968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2257821678249936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23013217043678913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29474470093299043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1681331325912503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2079539108058126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5216172805923271, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.019657686296345123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9330797807094442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.221600718302305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5565776659111303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24714310418662433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0509695798940184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08190490819079566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2209024655325662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4040615291855394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3427937950636828, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8791649974003903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05267312908474575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6494539189812585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12476659332794804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6568096656681801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8562564323029487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3833312704780458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9602008408395291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6040425375235683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9900687598909566, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7016707683202232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9254071565496922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8202909963938481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6615562793409828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5030475203262352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7118315694463646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.030596189580401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5259725962062263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3402100313184222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23645106378848046, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.608169489043153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8443961198501615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4235121976723273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34125628927627805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1294829914669966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6659707666341101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8945840949440993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6750801847498744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15559821898982373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.903210983262076, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5121933710633924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5881828042662021, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37825515113977626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23550171895868188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9919921404712979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7178424142376019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3589792918356882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38081581318075686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2790282574013776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9794524578202788, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9167120655004688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09927736908327134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7083705084514444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9773067613391426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6339067747685678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5787960803221506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8563620764484934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.791300306440123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7298370730143637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36530123541005355, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9190802038934025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3829657300031313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12292510041213989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2480921516057577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2751264186674538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7356374260245444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14019370090842442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13346130828195846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8791630815411029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8008745763873235, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6002820366754236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12819685848582374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7270238894374959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9755259533201208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23921927990878356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9939937858847387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8059922307849905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8175028359604608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5587055959905514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40881060513136336, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.21895729235589334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46625589329250827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13597681234817705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9331065994168275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05458542640779984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9594852157655878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5476946039142208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39603177353542907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9143957648092902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4546160225309597, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8337243062109547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11988304855865484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26740868123855144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8525363705526363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5332557512139104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22200033187876977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32444783304801206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8919886146573452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5702373128530669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5419539517697505, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.25039762049654457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12497322075665784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5865013052808066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6807372331180315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.885666824654568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5716955011655573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6085939027070455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9025225116027993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3030546777955019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4295656065215585, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2712636287106318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20575353318480638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13396224819293923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9868994685126047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32426245778379603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9638275158676226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5383273744670714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17670347737341308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7493313175142202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6204212285275705, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.04900902530124096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8426835623101789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.731681606306972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17038427076290774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49529908203066797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4728330899419628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8666356847952106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8548759418966334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7776897812913257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3146788776901339, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4777480419849598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47563164950484405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8611876979595849, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24417013366142615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.55544950502929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06618992912054389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7985787536274731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04127622243404594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23025029214663228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3227386004291313, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9298063039473266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12937652318421544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8344378702013213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6622623186993652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7514706903418094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4482508158472338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6410194721014582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5254519656383467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8510819379090284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2298941024981349, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.0392156494555751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2878346960910434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25367158187101846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.012541526610530429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.323833512816478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3882659874045673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18004130746050784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.787694739329633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8131153140628986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3026659174331321, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.45553124592615046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12298656979993994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7585581391873393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24375638996410443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7734050804365626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03389197816152545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03761169157098876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013162971852424654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6616112296149561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7673636789204217, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6337275073801345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5673248168635172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6672352965799366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18402086026240227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.529893987686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7239891565239005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37490800845622885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5962468653593409, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27124449315909294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16321542968451652, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6016639141825479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.615866092069772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44316538635068015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6661763246474903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9100873394943285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31426499476116754, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9024003460013221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44558468752428015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33086535026664543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5180289019801336, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.25193169864360465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5514628193790907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01784841742506016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0349153613237414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3830217425918989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08399635908693792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3413025749594978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5362031731626324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3248474674856745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6526039153713967, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.854967548667388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04859057891384144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4790602050005812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5520798229846253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6327838622860147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.68472914937982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6124107112793293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4851660590396316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3179457510057466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3157324690241339, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9119720229414265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5241108337197768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12982586279657982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1174396110684297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8656818245625613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28964247683043953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.738559863543153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7403822723003772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026242471788854083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7954220813731241, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.687893605190059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8562312891957622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8181407882488692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023037794801917588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6562032583362498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2950237595565903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.163806660859952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6885479426653969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.629646169927115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01714577346539503, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.587625451014187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4638859118204284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6234410894003517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33992553644221823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23639131344667397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9045191136789863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.016973536477433937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44846280402364114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7246532410697599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8701341373859122, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3161177620406759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1452019934294413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.913488160730805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36145116646431186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5831644338024156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.941638500388039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7743772599585044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39105819227719674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8230972601774758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9787877791673372, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8616382558766884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12814702272514022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28265735019348504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5473100876682018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4541967691704816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13955529439506487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1337874460131665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5519779600222907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5252463622847068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.042385224340125705, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5232721732132324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8351866885246373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0869786771503398, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0012392386641835174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6138865606951682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.433537190941337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5392373023168182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8937110914856532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7485438820641301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.014411268701512991, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7592713291713957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9415924139044543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6728336085499522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6399109140003179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9697800689780065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.361514372089933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7018019496182628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3150819547374666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7510027932816883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32949526738400525, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8030143169840811, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22979267493973698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9110220735237831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9003102861104642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9875045246419079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29675633566604254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8163481518177615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5461027452734413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9179286205141801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18751016053333802, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.12870384997204187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4994723821928153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.404261543346504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8949067595679236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.724897004783843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09800881790989013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12473866789824117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8599306072667685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6986471197992761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47958327193661665, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2580496746552017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20387066732785275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21081412236224395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7749798798166725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2567923043523246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6071763602729248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2044272352833132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19403844611785348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26403481580470056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2908844215573678, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.32745845046638555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6895210508513956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9461355208531617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40423052220286526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5151471990667758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9170800561632604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8954460290651995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33697158011547157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23836914385579688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9490072681401696, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4370863509408571, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31044533589887746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8782083666391629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7424490477825556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7528218946661276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9353707877663884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6512365719293016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.017468010818556756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4411627209810489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6217979171932406, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9414521935916369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3812458890902084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.56442278018599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8655733785331063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9456345356081381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6398978790965777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5013487059185417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6714075009661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8913517076927069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7764369508438727, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.04721829945439948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6328513934084932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6889086276405492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2444940524204373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06416932837529332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8157835421944979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2615114528186191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8190821079733526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43275964387002364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5740576726159783, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7861767482571351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5160911890238451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6509433893189696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388773725531791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5066491904809629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43992615999766005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9450469488217381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5503966481180174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.394257450170594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3848175754126548, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5989797896869131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4724791806027895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9225659326736786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6441628906208374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25856348060834544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1441265892119974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7164711403768003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3335566226106148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9090542208848924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7430741655873585, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.24604705364362633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.051078883315176515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.776053291928686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34174366713526716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2877382082710265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06553672452421222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8643440855153519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5513782885976082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6586517438410071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15657100808093372, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9228761915330697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0631127378326739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19278493971122668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01919016530542139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8456671655942969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6033509867427433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0856875310605889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8986050648846884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8199712147060185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9541226456813514, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.23290647025361055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6694950057723494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3495351874026018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947332717761941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5524661418191508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7100467341590351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9208302166008451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10945882684352148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9984047242268188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.136716758475536, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.006698313731534622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8399987183161941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9919368287000832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05490018713240441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8717502066190337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42668995782542507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9429813433794019, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.362375754887877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11278014524092517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9089593525851218, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3145984012670697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09268191036145135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9624370639131321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7986069568177279, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07068428314136477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.963321602063788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09823331323592677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32920314041196663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5334718945586785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.285703941928523, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.954711114052619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6794253113177002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5368750256057955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.667399589711172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.01456507629352588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18836393424806808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.316435900556455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2695060412831687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5069318019455682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.73157298708252, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9757600520167575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9009011975453303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6263994246559805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7761314950731297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5200848704019021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8190033668810275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6716268077246021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4000677489990061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8923541805246256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06965737503074965, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8671685230342951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6383074215814943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7585288898956297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3011634897641655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8138079019109339, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2152174769586599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.914438611995601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6603616266559229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23917359497113666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8323267231442526, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.45163307960773547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3370905086764193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6809591368488934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.663261687507491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3471322510561805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1273502267851656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09259122239373485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7163687623314468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9435188784645627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28816489227438336, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5310028857053657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9894014365792814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.401312245221201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6242514541307749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9395819169777717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2414585060698986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2740897226766128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9257488605745148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8253330308606217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5327769037500341, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3229916305067637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8194482773056537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5266020311926536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5246223753008128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.712068315980604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6958720025195118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6988369198758744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2750583534431925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37611193006039545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24929141341980987, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4548373935306613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2599490266979161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3519484710764551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10007140971072803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6891608543225689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9789080076793735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5158302562813768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40800501502295683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07498141971743655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4147719901249223, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6545053373041532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7268531747979343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15045394982033655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.020511214305342307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09236345633773424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22284791538292903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18200449137783403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4456227369358754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03174324101190873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.392359873013274, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8815291263334641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8233834917488361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39280749290148154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04581350469907797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9618827944574824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9106957724154137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7171277750682652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8672297811767395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16105427252580107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8837145766323171, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.22501478570504085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0935959867846392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4089753468845263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5812678215082676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6539050297517641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9078385223589382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3800227820235089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3373136485910859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21978647143743135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.047148670798803805, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8200917613339935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02578128442060601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6249403767516986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4107132712857684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.298153752211483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06141474256935142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9032450676755672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8705465415417881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10384049672991291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.770459669044222, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.993021557178521, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9411490122977055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9971925913282251, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14424494153988632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8205232537847023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5056941044343215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18087675057736408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8401109552569395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45294015840043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0721608657358832, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8091262495330349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.982483498712547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3235047944212832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4442729073988074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35043558553707777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8132179580206302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12491854856723794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16614705712936262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7945516279546192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1514927855540531, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9834124107540423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04164336860082618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9086313944993669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04840367374563215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8254137087663012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20956786456804766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16197563183860408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.672603499266897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7215348703120246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.609712307620077, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8428754800092497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7014577729828195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25180778116876135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5944683117217913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5812277031949613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16008239688287973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4723271509183078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3393170387355944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19810543620883414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06447985058907335, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4176905601623184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44629776075951644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20938139273640588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5648594223539258, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46549469616956984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17123399602767897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8433497833239227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8592904288997669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6033481380670302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34375406895417693, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7509071781834997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7564216607773728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47530920025504764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25559416001954993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04821517551646859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8105896927982621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07542807332575818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4521375077686234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.020227788242153766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21035201012331584, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.09536917446256599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9413946487383382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7622379861174524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19517500134931365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45555980971107024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6927030073475193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8060819901166247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.906875519750842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5974239236436178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8830793615751333, enabled: true}
species:
  - id: 0
    best_fitness: 2.6584240782091073
    last_improved: 46
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9937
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
        - {innovation: 0, source: 0, target: 5, weight: -0.9003393035112717, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.34739605809924545, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.23597817814962951, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.2375091220904677, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7330183497523419, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1818943440594214, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.24167913907965177, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8148976868317892, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.2425223364702156, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5261564487614687, enabled: true}
champion:
  fitness: 2.6584240782091073
  generation: 46
  genome:
    id: 4694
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5802085026290849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3324160514349812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7149871113177515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7438226306534925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0668676829600503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2768070896739272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26279540512278454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5778417206527033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9152518156471436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6867954943752088, enabled: true}
history:
  - [0, 2.558797384949664e-94, 2.5587973849496636e-96, 2.5459712521261805e-95, 0, 39, 1, 6, 10, 0]
  - [1, 0, 0, 0, 0, 100, 1, 6, 10, 0]
  - [2, 8.027165403332727e-33, 8.027165403332727e-35, 7.986928731892939e-34, 0, 226, 1, 6, 10, 0]
  - [3, 6.110871412763339e-22, 6.110871412763339e-24, 6.080240285473505e-23, 0, 396, 1, 6, 10, 0]
  - [4, 0, 0, 0, 0, 400, 1, 6, 10, 0]
  - [5, 6.130952270167801e-283, 6.130952270167801e-285, 0, 0, 588, 1, 6, 10, 0]
  - [6, 0, 0, 0, 0, 600, 1, 6, 10, 0]
  - [7, 0, 0, 0, 0, 700, 1, 6, 10, 0]
  - [8, 6.110871412748316e-22, 6.110871412748316e-24, 6.080240285458548e-23, 0, 845, 1, 6, 10, 0]
  - [9, 8.930021472991995e-84, 8.930021472991995e-86, 8.885259178719406e-85, 0, 925, 1, 6, 10, 0]
  - [10, 9.201735494660623e-53, 9.201735494660622e-55, 9.155611216765354e-54, 0, 1005, 1, 6, 10, 0]
  - [11, 2.3035127764275313e-21, 2.3035127764275313e-23, 2.291966273759986e-22, 0, 1132, 1, 6, 10, 0]
  - [12, 2.4994187291760446e-63, 2.499418729176045e-65, 2.48689023559916e-64, 0, 1258, 1, 6, 10, 0]
  - [13, 0, 0, 0, 0, 1300, 1, 6, 10, 0]
  - [14, 3.163450340575335e-68, 3.163450340575335e-70, 3.147593346783112e-69, 0, 1409, 1, 6, 10, 0]
  - [15, 6.396740884229933e-106, 6.3967408842299325e-108, 6.364676818235072e-107, 0, 1590, 1, 6, 10, 0]
  - [16, 0, 0, 0, 0, 1600, 1, 6, 10, 0]
  - [17, 1.0983401738613481e-182, 1.0983401738613481e-184, 0, 0, 1721, 1, 6, 10, 0]
  - [18, 0, 0, 0, 0, 1800, 1, 6, 10, 0]
  - [19, 1.649694661e-313, 1.649694663e-315, 0, 0, 1997, 1, 6, 10, 0]
  - [20, 0, 0, 0, 0, 2000, 1, 6, 10, 0]
  - [21, 2.709730369018479e-240, 2.7097303690184788e-242, 0, 0, 2106, 1, 6, 10, 0]
  - [22, 0, 0, 0, 0, 2200, 1, 6, 10, 0]
  - [23, 2.93514215182369e-175, 2.93514215182369e-177, 0, 0, 2367, 1, 6, 10, 0]
  - [24, 0, 0, 0, 0, 2400, 1, 6, 10, 0]
  - [25, 9.448525102603307e-35, 9.448525102603307e-37, 9.401163776276839e-36, 0, 2554, 1, 6, 10, 0]
  - [26, 1.2678464158777715e-200, 1.2678464158777715e-202, 0, 0, 2690, 1, 6, 10, 0]
  - [27, 0, 0, 0, 0, 2700, 1, 6, 10, 0]
  - [28, 3.5672288771820803e-85, 3.5672288771820814e-87, 3.549347918080128e-86, 0, 2857, 1, 6, 10, 0]
  - [29, 1.0029261025520019e-100, 1.0029261025520019e-102, 9.978988723855477e-102, 0, 2986, 1, 6, 10, 0]
  - [30, 3.6899284283246e-311, 3.68992842835e-313, 0, 0, 3026, 1, 6, 10, 0]
  - [31, 7.906098174419041e-259, 7.90609817441904e-261, 0, 0, 3105, 1, 6, 10, 0]
  - [32, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492533e-05, 0, 3228, 1, 6, 10, 0]
  - [33, 0, 0, 0, 0, 3300, 1, 6, 10, 0]
  - [34, 0, 0, 0, 0, 3400, 1, 6, 10, 0]
  - [35, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233519e-34, 0, 3568, 1, 6, 10, 0]
  - [36, 8.488933827391476e-201, 8.488933827391475e-203, 0, 0, 3628, 1, 6, 10, 0]
  - [37, 7.331400616182085e-105, 7.331400616182085e-107, 7.294651509496912e-106, 0, 3764, 1, 6, 10, 0]
  - [38, 1.0162007528166402e-128, 1.0162007528166401e-130, 1.0111069826308463e-129, 0, 3889, 1, 6, 10, 0]
  - [39, 0, 0, 0, 0, 3900, 1, 6, 10, 0]
  - [40, 0.0022555467553589167, 2.2555467553589168e-05, 0.0002244240685388716, 0, 4019, 1, 6, 10, 0]
  - [41, 2.4994187291760446e-63, 2.4994187291760452e-65, 2.486890235599158e-64, 0, 4189, 1, 6, 10, 0]
  - [42, 0, 0, 0, 0, 4200, 1, 6, 10, 0]
  - [43, 0, 0, 0, 0, 4300, 1, 6, 10, 0]
  - [44, 1.862743774012543e-164, 1.862743774012543e-166, 0, 0, 4481, 1, 6, 10, 0]
  - [45, 7.581701149200623e-163, 7.581701149200623e-165, 0, 0, 4515, 1, 6, 10, 0]
  - [46, 2.6584240782091073, 0.026584240782091074, 0.26450985603198085, 0, 4694, 1, 6, 10, 0]
  - [47, 9.519371262225895e-294, 9.519371262225895e-296, 0, 0, 4778, 1, 6, 10, 0]
  - [48, 1.4058861166433316e-154, 1.4058861166433316e-156, 1.3988390240627329e-155, 0, 4897, 1, 6, 10, 0]
  - [49, 6.295812674013568e-238, 6.295812674013567e-240, 0, 0, 4962, 1, 6, 10, 0]
  - [50, 1.6797427142190966e-19, 1.6797427142190966e-21, 1.6713228982193756e-20, 0, 5053, 1, 6, 10, 0]
  - [51, 1.564791258531141e-238, 1.564791258531141e-240, 0, 0, 5163, 1, 6, 10, 0]
  - [52, 1.9260875074706627e-244, 1.9260875074706626e-246, 0, 0, 5232, 1, 6, 10, 0]
  - [53, 1.2556157205792473e-118, 1.2556157205792472e-120, 1.2493218678099268e-119, 0, 5352, 1, 6, 10, 0]
  - [54, 8.451782167617943e-89, 8.451782167617942e-91, 8.409417077941611e-90, 0, 5495, 1, 6, 10, 0]
  - [55, 5.023071208259318e-155, 5.023074052770405e-157, 4.997892719322555e-156, 0, 5549, 1, 6, 10, 0]
  - [56, 2.6207852121615946e-85, 2.6207852121615948e-87, 2.6076483614555918e-86, 0, 5654, 1, 6, 10, 0]
  - [57, 1.3540082812913828e-95, 1.3540082812913828e-97, 1.3472212296232527e-96, 0, 5775, 1, 6, 10, 0]
  - [58, 6.130952270167801e-283, 6.130952270167801e-285, 0, 0, 5851, 1, 6, 10, 0]
  - [59, 4.710762391466365e-172, 4.710762391466365e-174, 0, 0, 5996, 1, 6, 10, 0]
  - [60, 0, 0, 0, 0, 6000, 1, 6, 10, 0]
  - [61, 2.148967799809217e-281, 2.148967799809217e-283, 0, 0, 6100, 1, 6, 10, 0]
  - [62, 0, 0, 0, 0, 6200, 1, 6, 10, 0]
  - [63, 9.03328030755555e-28, 9.033280307555551e-30, 8.988000421880398e-29, 0, 6399, 1, 6, 10, 0]
  - [64, 2.98041068387675e-40, 2.98041068387675e-42, 2.965471187875713e-41, 0, 6413, 1, 6, 10, 0]
  - [65, 0, 0, 0, 0, 6500, 1, 6, 10, 0]
  - [66, 0, 0, 0, 0, 6600, 1, 6, 10, 0]
  - [67, 3.751082087958496e-59, 3.751082087958496e-61, 3.7322795530743796e-60, 0, 6724, 1, 6, 10, 0]
  - [68, 6.562914584252396e-153, 6.562914584252396e-155, 6.530017562134951e-154, 0, 6889, 1, 6, 10, 0]
  - [69, 7.622943167354098e-102, 7.622943167354098e-104, 7.584732685295074e-103, 0, 6997, 1, 6, 10, 0]
  - [70, 0, 0, 0, 0, 7000, 1, 6, 10, 0]
  - [71, 3.4486244264355596e-77, 3.4486244264355596e-79, 3.4313379796024e-78, 0, 7144, 1, 6, 10, 0]
  - [72, 0, 0, 0, 0, 7200, 1, 6, 10, 0]
  - [73, 1.9733281334438485e-80, 1.9733281334438485e-82, 1.9634367020656897e-81, 0, 7326, 1, 6, 10, 0]
  - [74, 6.130952270167801e-283, 6.130952270167801e-285, 0, 0, 7481, 1, 6, 10, 0]
  - [75, 3.846662119304575e-234, 3.846662119304575e-236, 0, 0, 7544, 1, 6, 10, 0]
  - [76, 1.4903488901896176e-240, 1.4903488901896176e-242, 0, 0, 7635, 1, 6, 10, 0]
  - [77, 0, 0, 0, 0, 7700, 1, 6, 10, 0]
  - [78, 0, 0, 0, 0, 7800, 1, 6, 10, 0]
  - [79, 4.493980052979529e-153, 4.493980052979529e-155, 4.471453695322369e-154, 0, 7938, 1, 6, 10, 0]
  - [80, 0, 0, 0, 0, 8000, 1, 6, 10, 0]
  - [81, 3.869707366253283e-94, 3.869707366253283e-96, 3.8503102147009676e-95, 0, 8155, 1, 6, 10, 0]
  - [82, 0, 0, 0, 0, 8200, 1, 6, 10, 0]
  - [83, 1.1914033594857642e-85, 1.1914033594857643e-87, 1.185431375214958e-86, 0, 8371, 1, 6, 10, 0]
  - [84, 0, 0, 0, 0, 8400, 1, 6, 10, 0]
  - [85, 0, 0, 0, 0, 8500, 1, 6, 10, 0]
  - [86, 2e-322, 0, 0, 0, 8624, 1, 6, 10, 0]
  - [87, 1.5909869822772937e-13, 1.5909869822772937e-15, 1.58301205996608e-14, 0, 8799, 1, 6, 10, 0]
  - [88, 1.8650005170758436e-91, 1.8650005170758435e-93, 1.8556520846878126e-92, 0, 8811, 1, 6, 10, 0]
  - [89, 2.2536917402704392e-153, 2.2536917402704392e-155, 2.2423949686800432e-154, 0, 8938, 1, 6, 10, 0]
  - [90, 2.9761098323266005e-80, 2.9761098323266007e-82, 2.961191894614461e-81, 0, 9057, 1, 6, 10, 0]
  - [91, 4.1108319250881236e-43, 4.1108319250881234e-45, 4.0902261215195057e-44, 0, 9176, 1, 6, 10, 0]
  - [92, 1.8710063495810744e-82, 1.8710063495810745e-84, 1.8616278125798864e-83, 0, 9284, 1, 6, 10, 0]
  - [93, 1.2155198666856294e-187, 1.2155198666856295e-189, 0, 0, 9395, 1, 6, 10, 0]
  - [94, 3.9122169332089954e-195, 3.9122169332089955e-197, 0, 0, 9403, 1, 6, 10, 0]
  - [95, 3.038296150708851e-73, 3.038296150708851e-75, 3.0230665001647165e-74, 0, 9513, 1, 6, 10, 0]
  - [96, 1.4670892651894382e-254, 1.467089265189438e-256, 0, 0, 9650, 1, 6, 10, 0]
  - [97, 2.593669466275363e-270, 2.593669466275363e-272, 0, 0, 9718, 1, 6, 10, 0]
  - [98, 4.1295101740356703e-81, 4.129510174035671e-83, 4.108810744569462e-82, 0, 9831, 1, 6, 10, 0]
  - [99, 1.0858866593463764e-127, 1.0858866593463763e-129, 1.0804435841713182e-128, 0, 9919, 1, 6, 10, 0]
# checksum fnv1a64 dae1a5ea64b3bee6
