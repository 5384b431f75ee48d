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

rng: 6827726489028930911 10484262093245714174 12316001103984240378 17263982623394222740 260365378159317424 2628964065598945144 8614265742469205037 9866669690948256504 8323301684482861381 1037127867755899083 7980715727839051505 17707773136043752714 11528984768186865011 10360271012485208097 13280839099557517567 16087332439955497007 17305017558029698292 12000032067865302826 17621680264246801484 3607457531475911195 14657464444791347759 9354870671084545650 3136357705422800859 15372170792911455362 14803618306286714857 6585190469339271857 54261538754382833 14367459105408777712 10375044922719755037 11163519461093827333 4767802569825103271 4812012216945590750 8861527308744578899 2291070014928730531 14574351419820931138 10477257093249080840 14423297726373992654 599305448922604111 228972262665131116 23225973559417141 8094941030445933150 11560444471312853296 18303805875120174393 9305946326686790175 12754303388685181482 10019322953363893245 14304044027397677160 14166388355830607058 3016843398321981073 14381361103372732573 10292221991269356826 16267065289363367907 7614918020980031692 7753797677755933725 8876023750468674442 14807790033815728837 5099930731643303512 11885060703073974692 3560475758565611539 14365544899185764041 13906527712066702719 10382238994260413935 15346698106215887041 1851727573283151905 16173266749448781810 9762590654767475526 758317259876395764 13716753741853091617 4144655336916194487 7151855788824234970 15776876002225189190 8833022969363603109 14619682195973241963 13663413879745816818 83030968434125660 8288047016721814887 17546658028985272228 5427842444154825836 7423250376854540958 1398149586950637810 7702258559076450431 14097559588859089332 712278945574993217 10049425500952899331 16186375897480708196 12277285729328736936 6117999593173819323 164417862568445041 7178112030407971382 1652069695558074850 15402372566430085378 8377554310748477804 3988052983545019126 12470891213944127984 12437270262554000425 13892193071972658873 1693909170740858816 9585915351980917631 11826123910067052004 16451959616472842493 5900393023584839906 467883093676396532 6447763585998657616 1329780550408113024 2117999322170352648 628285351267982033 14170521057469098463 15949051955972210675 6503797697614375869 8246346683761754804 16866118863882909233 3835816595883630854 4361284791300241266 6712660044153221643 15428635303605298744 13939294993799838952 6751189113914777974 5722775386791422596 12545244489226147251 4616528597516722414 6202240801983804979 2236191168669719522 6765672730289512561 12044902452642894112 16446999044131893356 6031362378120513354 8574563628566789705 4772051139882247568 2813023855905381030 13648974961419255645 14646227496935063731 5035763046190299686 4578718607039484636 17990733251728347412 10250073386130985274 11377128541662164038 7768821873687372409 17742554976666200669 3675937556880925840 4426296599467448625 341837230936998819 5425379962232704358 10772269569749292785 885182570841078388 4735279661819794601 7669497485349370536 5738409041736121192 11174724595882695629 9490265292806912835 4121520272988757333 6478008343279798773 6630448849473208362 9857840605105333471 15213113111959111118 6251216427592973591 1950149681751106798 2830463455247292799 2226646622636195723 11892561332662668294 4280157204569030898 12723906694609982131 12500887522352063803 8935958914225174293 13522382548322235905 1061850121894503349 17901038978552738784 807429593872396935 1210961010199857610 9572647809601061680 14378922013061998294 13257137485134540467 1219737445469072310 8148574628926628025 5274809377154715397 6000502455158125158 16037819731827332449 13313115154392212743 5338335148826523626 6297344226261777156 7387849375316969336 6939471569720391097 2479359828395765994 11699413370144116972 14637549833017891761 5861440382526127375 15679895485776517901 12509164693615817981 17554688097609393091 12893715673349672195 5439819222051114318 7440931343213853007 2132933386875106351 968763500103137908 1228897886100706362 678063935934568808 7830789542414859980 17707199322143719255 7957905059977597974 17197340659472591348 8607390796073225290 92624645491517073 15658616515828789812 6942039435856055540 11105964497145598162 12512765338788975857 14008811855866572336 8067335335228739918 4661718708895085516 10157822297463743785 12583236265234928732 8306066038006795603 11427400955208181728 5838242108486301641 14616564122968453316 3462707711722568309 5403972967983595922 1459405233874331197 16307455844556297857 17630972665593933890 5522095856572332730 6888292008143490211 6939240211797858019 1719116934431513455 16241277799957022064 9618214611084781262 1740783322593375920 9902928747857863447 18246009099395165389 4634426557342642164 14414217127507891139 14579794145455277034 5777965156424349008 15184155257119020236 859440547135349463 529745447605467964 14915046634633049330 16530595384393458958 531911101418196127 15701933020814074739 10392385095234849352 10045793326289737218 877498731296818586 2674179676699962784 7700346853123855495 15826811381459197897 14396706821913802363 12000940804096876518 12453206246057133142 13586202043099009888 14397406760631372088 15891167983477101475 12962677743836532341 8991355599554433338 1749704741367633478 18230377491113414879 12058635027805181408 6701340227248749698 17822855741676007288 7887141658749738755 16645533613636509654 9373218776821197341 12411407450660594273 10465879212146719587 7733743423685680223 1764867266922598030 4332351530777854212 438209439976267307 16735348436361842150 14081412604469402853 13564846132700000346 7570365849646676512 7336763499861785771 12215363469171054931 10398781390036544488 7130267737586733451 3383472401373451580 14406171526474565088 4158447313501548815 10720655557405278978 17237149753357462530 11106022892986835467 6205079081701791172 11720903804543011882 10683903549228686900 5418334253261546702 4823648435403651542 18023685933884694060 10113057281494429329 3466917631467111778 4768652979239495745 7745076787339072918 15120725043519305121 11708685321761824152 9624300119184876158 4244539669283893895 7205648369631381551 9880191762712496016 14296680160515308750 654143745153779445 16027775206195382699 5050383095025102612 3801645860587318065 15384686717271652227 12652131788652956758 13537052998454873079 1331385705804682527 448291624193875225 11027384552104001734 2324168979150401100 11667536658221032112 8756408139570158524 13482765979133389736 197
next_genome_id: 10000
next_species_id: 141
threshold: 6
innovations:
  next_node: 18
  next_innovation: 38
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [1, 14, 30], [1, 16, 34], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [2, 15, 32], [2, 17, 36], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 10, 22], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21], [10, 6, 23], [11, 6, 25], [12, 7, 27], [13, 7, 29], [14, 5, 31], [15, 5, 33], [16, 8, 35], [17, 8, 37]]
  splits: [[0, 6, 11], [1, 5, 14], [1, 7, 12], [1, 8, 16], [2, 5, 15], [2, 7, 13], [2, 8, 17], [3, 6, 10], [3, 7, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9454290217370014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6249941545832629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.52133940488826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21734390533709458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43211104285844415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2895656911193307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.004349715955988209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8078021038659465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29834326862811134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8795941434047589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5008930169826122, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0458382171993725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.813101901715834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1442383213372693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21734390533709458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43211104285844415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2895656911193307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8926939192883524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2415734591664749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4008596395225152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5008930169826122, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37772275113660636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9372672717954598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1442383213372693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5376358232766367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6369304749575025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5032366052234654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5464513659789503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4830768355271446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2415734591664749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2492308912544487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3613117403726944, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08589337553034268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49921197138028645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5376358232766367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2978446801570436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48379503442281235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5288227141600099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226218411482489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7621638386771754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6626366221249856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6853391346332072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7346453838636577, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08589337553034268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3175801476741973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8433850867071448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21734390533709458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06340261348576076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1803421178807082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.004349715955988209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2105824675297285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3742693283552176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7621638386771754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.35058295125157835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2245247116290347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5434541458159539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.062397912928827, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5855301465161218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0635008654514333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.52133940488826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5376358232766367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2895656911193307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1334003192290638, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8078021038659465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20447179348616673, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4687383478855167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.28674284866345, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2609901439333051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32290601778871575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8433850867071448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5376358232766367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5288227141600099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226218411482489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7745105631562186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6626366221249856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5434541458159539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.062397912928827, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1907535877276474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.477460981571353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8966623007905017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.52133940488826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21734390533709458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43211104285844415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3717463472563548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06354537137794958, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7698368546944965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0362106353913147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226218411482489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7621638386771754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19355735544529432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8795941434047589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5008930169826122, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11394142681456926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9540674995856762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8433850867071448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5376358232766367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2895656911193307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.90928240223141, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1772237063360298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6013144701938311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49362184595445235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.141477765543632, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8795941434047589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8853551290958883, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08589337553034268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3549533320177476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8433850867071448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5376358232766367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5288227141600099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41068788685402735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1527568265273642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226218411482489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6655007306376348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3996460701054245, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5434541458159539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.062397912928827, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7650058100490182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.266849055818284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0606513917781837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099540030802232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19132265226720274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4919917471427377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6369304749575025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5729353039672538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8447163938051752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5250467906802214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3612218807367817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3429484697841019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2415734591664749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2492308912544487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.173369637056723, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.728169359463026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2292872527738954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.052674525103058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.69659297757568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4551019746716458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07620835860261585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7695389916156847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4221168849919559, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.405122250587043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0038109268114246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9060426633022647, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7977412614204946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9956879974133694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6027048696803075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.136020805579477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3958210039744191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.672191772116806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3584432217952053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30030142877899685, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2852717723419183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1318271190490394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3716225293699227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6175907628721162, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.842119711312202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43651304891131654, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.858689789629463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9616319334370675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.643513599589435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8119651313398758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2391738357412997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1628899979646717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8183246864218716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5488056355212578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4222281216124758, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3102743427314785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15135594593029514, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.695392822990796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8635426224546046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7496189587638764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4302594958585773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.139311133987432, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8984637144750709, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4894077170258426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.795348446301562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2784532942602356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.106096403754968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5524432857324646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1268173610835581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.514185688968935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0813920405991984, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44721963531582126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6077073578779785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9185710966299263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.085656612436117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.468278770204723, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.134827032811718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.373366751730703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.039814382477431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.010037034325792504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0708015840945115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5067160640341681, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07290823298299615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03929535647845622, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4609561436588003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.9265377739730076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6180617877215668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4271310394386783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.452404375190081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.790054594717664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3740725820606402, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4744876481409883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.580329337438755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.416594262511566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2964573406252476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24495823705187303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2637987056521763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4589348061868073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2093027965294643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3452509626022403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1367797922196705, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.4585556034915745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9959574919962804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8976358656918912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4963273806331019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3015145712954076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.523120766563441, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8892959879744948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1434476524590427, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.338624228806979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26632868019725575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5222933451158278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405475380710703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6364357377411298, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8056623178215538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2831680525309816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7937227120926251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.029510463733726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4369918075410008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.067605472039682, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02323850069514502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2281885569524922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4094304754991859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.218055147584156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.677369281981874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2135472906109022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.324530538907488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48136737998986046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32671969164882136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4065049204353413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33122752633673075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8490676903420029, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4269275627905058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6925179853344212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4111166454120752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3892222024344009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4576720615496146, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4169683479170807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17231352428574842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8847524618828708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.362783743209377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9339167906927677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2695752170324783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6686058146466438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0839039744507075, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7829036599860055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.864936267563644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5435645960827897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5313457067836214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6063520281273407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6915010596638357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17743691975060705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8559126923965993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.475120489609564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7035381181943614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7973548225254181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49598306940161585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.804580911847381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033951082998887105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7409473917775342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1364653530491724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8662813281811825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5719797036149445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.666997058111379, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5901730323823804, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3272675751167806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.128385633594276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.96727953419508, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0370065815975145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.01112937997374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4744053585549717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822230790100227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4305985192331344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27823072790138514, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6836847896491594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4023793012322834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.474273293582625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.998609014166981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4303389634671628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.601641375050455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5691619903298886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9020907763712972, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5867360139614304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6340316875870287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5247725422733431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38231478982112344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0006249477843654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0266568465310288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.328691022554283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7295495375430634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.517506638518329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.601641375050455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.047624318389117515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8134719560808619, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14104983639738905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7152921534827095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0590512052775678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0006249477843654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3208985894866114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0266568465310288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15588398028594894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.998609014166981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.057800971342648444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9326372644399379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6048105601796228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13432355436606364, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9161602852529228, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6836847896491594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0266568465310288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4291934948174112, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08582274221215552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.587210114661421, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4303389634671628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.601641375050455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4128466552669567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2557442769926044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3442542654191385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1382347506735586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9403758252868489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9215907714833723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.138675861743374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3208985894866114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7161941583060778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7692858061417487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4744053585549717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822230790100227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15652876575307406, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21535483527412708, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4548231651587862, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6836847896491594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4613259469481169, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.179089510507689, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8868117916429448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4744053585549717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8471479673263407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822230790100227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7015615441532709, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.007225765764850234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5222060156548898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30609442111927665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6836847896491594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0370065815975145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7668535181329699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5691619903298886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8184921633629152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5035907664507875, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04120016311719715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3208985894866114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7161941583060778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0816872443299275, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5426390959747591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0309180868904841, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08509645592066883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41726232166581584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2458689299307957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11347714991997893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.480805848028446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7688704490350762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.474273293582625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5583883732962833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7549096288839053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4398141014349686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.601641375050455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14104983639738905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4509753457084944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7134941041941574, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2697854826268038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2947442607250976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0578810463771484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7987843007709503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34167981058474434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.46487276395918153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.788898470976672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7248604823592311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18204342018055875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.03691523580669, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7845143938506567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.424254003311994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7897490684955787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4175696383127173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.262220584327202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3345274399881393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04451953577503487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6439811903675964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8949162851659872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.788898470976672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06382002474457427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18204342018055875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.359587772734569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3010973787350195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.853009778846918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6925446857344661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0245882753785334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6747830217086412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8703830219968598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23255735538849448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6319503890416748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7444654645020363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.781031764400671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.857421492539636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31528982670783123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8709407136278364, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.540296414274112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2947442607250976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6574029714650957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0578810463771484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7987843007709503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5790478435610729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4578982250914215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7649721263649216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7248604823592311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31528982670783123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5943869566110895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44418072709288925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5042903366528881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9877480584678069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2245725301644756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17345453654308773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34167981058474434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.46487276395918153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4959412801612535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3763869699627933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.857421492539636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.773713509754361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31528982670783123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9449287955874375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6405420692962629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1466693351893131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4827237491361105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.776406844581785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7987843007709503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34167981058474434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0396536282595623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7649721263649216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42638090073952273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6221980868691881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31528982670783123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2947442607250976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8636281934936487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0578810463771484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.194804484428409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.02863722196522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3919905780961646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34167981058474434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3599817520536477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.896108689737775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8650862604839213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8003679573533496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9502018162931808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.448378653434073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07587565925031325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0017995964711846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7274681214867154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8297836344116462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27783911500597436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1968925028738213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6055049370760786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.869670035726501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.226018986551325, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9502018162931808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.824303681270818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07587565925031325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0017995964711846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7111303465772365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7461606725683798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8693330725893378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8297836344116462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8706461768497231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.386932951892868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30203631997965946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.595971709592507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15151940886679405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3968345047594335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.226018986551325, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7110216745091995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.448378653434073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07587565925031325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0017995964711846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7274681214867154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0617299311478292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8297836344116462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27783911500597436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6937200499141634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6055049370760786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.836256803643356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7727115116827146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5618029765383612, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2597760228971981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2513719603612772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2851675121129309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0017995964711846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7274681214867154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9431753999482675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2636026721131559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7276999346500403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27783911500597436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7111492368103987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1968925028738213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3215290983369852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.836256803643356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3605217426967604, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3911139554265428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.795589141430858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07587565925031325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0017995964711846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7274681214867154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.075476254440532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2979519373016899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10115843591226087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1968925028738213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6055049370760786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.836256803643356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2193626589184408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.226018986551325, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3285943466664034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.448378653434073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16750124040188547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.816910608997543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7274681214867154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47849626952028984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8297836344116462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27783911500597436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5832093633258024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.40760919478293867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1745744617150966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41778797159618025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5618029765383612, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8693307277381614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.448378653434073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07587565925031325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9711675017765105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09865531655512694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3785184143766132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8297836344116462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21370217807939915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12356807559966436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5674039708584244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.309614667673507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1862014817597113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5618029765383612, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7378259788404776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812167404160075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0973197689297507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16818045545073457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8297779759553607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.907306165184724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7226009208251716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14415673983611588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.75444209777344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1503393294723994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.115248213734525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3723730951355493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2652459944264334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1939696692857551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19115113017377844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7378259788404776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2447069466513359, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6333770157051026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5693319986843643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7860896045900543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5843282120339777, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1503393294723994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5091538297370135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1939696692857551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7378259788404776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3834359772392104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5693319986843643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5843282120339777, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.331388283968225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37564263336519643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7378259788404776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2988818006071594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0839378322479565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6352828816609308, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4760446789170776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5400057717220945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9002985622867468, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39892112474538677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2543121419626315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.776725285585759, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1939696692857551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3577649430799437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4363289122149276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5693319986843643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6253225373071416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9832275766732042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2884448322127509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8399033377272298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16130208215432495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5962902537221392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812167404160075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33941708269780746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17048570863356682, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.189698916280236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.712188221984522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1503393294723994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6330253886505482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.453837255182556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2662442410512911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1939696692857551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2935038160439367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7378259788404776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6293974106676666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2615524329089114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0173383728292045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5693319986843643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9074989066071106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1939696692857551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9567477452535135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5598262770228266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812167404160075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5843282120339777, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7647637429211347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.380541899722415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7938516081485154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38969134548189144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9207561070911339, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9673638071740234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46103783588861524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12404869423665456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9927677093639076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7378259788404776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9863425359448558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812167404160075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14851230173725655, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5706788324838095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8473892352860721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9456923417788594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.232494161066243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17591202657224686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9829844618117864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43587864916857205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.598092214358918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0981551323333636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.216040836590227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5140978138348844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4010958840550236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28824280902097893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6889845202011136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.773759222234685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.139520856264539, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41673278795496904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8563971204519834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.246523642678738, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0036940374333369608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.064137249699342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8934643654603107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0981551323333636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.077162107168768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5140978138348844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.648095904332675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4010958840550236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500916068520528, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25159159368794626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08726120825903216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4530000646002185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8563971204519834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.246523642678738, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5115579874650407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3069053384758103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.353716478839161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.192494911844213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23881707024914767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0402200758831563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.866070446033193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3861803290226011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.013472488398336258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2573591918571527, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.391322741114275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04919805237384445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8458525434365312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9408923677984105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.064137249699342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0981551323333636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6987312277085054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.216040836590227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9498149743963368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.774584329079509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4158384726862221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7403231743168004, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6889845202011136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25159159368794626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3946269477271658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7086247099914174, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41673278795496904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8563971204519834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.166593451875988, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0036940374333369608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.064137249699342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0981551323333636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.216040836590227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5140978138348844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4010958840550236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7462387116667943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6889845202011136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07225790324387449, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7086247099914174, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7729980630096644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7867177914101433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5280102087095473, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.689605006829012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5941452578470732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0981551323333636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07088034586685565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.216040836590227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117366894852052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5140978138348844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.066942284630664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6882085671568445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4010958840550236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5683337428194741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25159159368794626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7086247099914174, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08793992759436642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2858708069486842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.246523642678738, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38611144810117026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19176885856208775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6063357097970792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.094020108684005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.840550325427629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4010958840550236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8371448356920467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6889845202011136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3551621292172767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.951121412999165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1870228087709181, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5893027174273888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.565112634290671, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4332390366853973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.3423821846517905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.807972477642674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3852114000714598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9807588231909082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.091479442219267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.321512275738584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.443065555569906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9074981168571132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7979930822245453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7110629997978005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7936318586066236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02542363844876061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41078347425646833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34978768259605364, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.414109974647303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8329860696851665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06292534617889659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.494499769629833, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4311543473059138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.3423821846517905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.807972477642674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4882394850561525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9807588231909082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7715483177283238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8108560350126945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3486797153997274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9074981168571132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7979930822245453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7110629997978005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7936318586066236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02542363844876061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4556668646009365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5765349414178567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.414109974647303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8329860696851665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06292534617889659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.494499769629833, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4311543473059138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.3423821846517905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.807972477642674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2509791861290167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8459915082164422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7715483177283238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.321512275738584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.443065555569906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9074981168571132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7979930822245453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7110629997978005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7936318586066236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02542363844876061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4556668646009365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38874767833116164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.414109974647303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8329860696851665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1651062054383466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.494499769629833, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1534027080308621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2955388600703603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2861895648307964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2498935783522815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.581991269496496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6475629205591997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4969089903944829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44936638385522243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0041153861877623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1635413986984096, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2955388600703603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2861895648307964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4097611086965922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16828602820109462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.014478619949944843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0812551358493294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8820259419942079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1635413986984096, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2955388600703603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2861895648307964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4097611086965922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.665187998391336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13245001764235564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22411758650321378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4987815406076046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1463227980853008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5272166725562353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7714603563847026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0041153861877623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1635413986984096, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5354687031618072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.8888764777466776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3690470047372556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1597975884352113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6828919243070244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8766054067740097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9249654089326522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7042809895261906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.446728992080042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6992458874555049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.457399024953927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30068422563505115, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2968464981494485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7642904812391498, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3805474297546423, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5354687031618072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.064137249699342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26827216567435686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1941271483115248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7186343233788685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8310963078767544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9249654089326522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21882877520302213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4387264914413345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.000299973188625291, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8271314717441354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22362052005998923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7642904812391498, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3765956750906652, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.695266209563935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8651244845496089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.22316799250179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6208115610745198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22012328344047058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6208986288635971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.321512275738584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5876012073880337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6763639586927506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5862941784040832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7936318586066236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4556668646009365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.666319022488729, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7304353350789989, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10466101628448715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5929483345711571, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6542036303867493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.296393224875205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6416981376002053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.629394791718313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.992117446257946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.060072921381276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9304466634085634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3954496167781065, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2154679092307195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.296393224875205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8982787081648271, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3677377145075362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6416981376002053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6906052786246171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18076642486273176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0433119599498006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9045944952633462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5209797831946723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3954496167781065, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5493281428397057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.680210571251322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8620178903935866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36246725956863246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.320589803813157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9162260586193857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05783810460784389, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2154679092307195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.296393224875205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.787593362569169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6416981376002053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6906052786246171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07952265755138496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2746778618791414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5209797831946723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3954496167781065, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2154679092307195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.296393224875205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9607194940251598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6416981376002053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6906052786246171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9345344258068153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.351391977099104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5209797831946723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3954496167781065, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2154679092307195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.296393224875205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5250919192872905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8100082344337574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6416981376002053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6906052786246171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6444578994982508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6619362514308947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.61963731414823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5209797831946723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0129453887572548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3693426600254411, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2154679092307195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6959623533496835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9429257848818593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32091383805923757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6906052786246171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7759756452915585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4786922872236123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5209797831946723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9217245267974641, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3954496167781065, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4876119337386027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6107595151858085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.185866991215762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8733420593676062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8230133885369841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7634455371779223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8812613465228577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2731407051531552, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5209797831946723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7888327731238616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2641222116193873, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3954496167781065, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2154679092307195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.296393224875205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.7438829896557797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47383251525075587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6416981376002053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6906052786246171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28628408000516026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5209797831946723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04710922174744442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7145463775643142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3954496167781065, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1522984366468054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.296393224875205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.505369303507027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5600923595837028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.055320857476723884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6416981376002053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6906052786246171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37429971520234195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0849558095874827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5209797831946723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39381015574289857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9498484039244041, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.592877968930732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.296393224875205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4441305135687257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4809448208686042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5000286782722296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5960015646226253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.445197660518109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6416981376002053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6906052786246171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19865510980350995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5817063456001673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019271383787635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0839120547549594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5209797831946723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21523455376453188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4467916389468951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3954496167781065, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3220910619374462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.888507254066937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36947211811592706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8350400168007115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8887720192301978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3811638412823446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2515703411795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.810156748884906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.405882787458976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19446530166805992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6088417226425864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7645256137057289, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.014892468620344879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5497097681333997, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03157504259978647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8911636289288072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.008593846458864, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.888507254066937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5902893248904912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8350400168007115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8357723117565434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8685175574502351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.810156748884906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.700557344076436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19446530166805992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6088417226425864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06560247072655381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7586197068364773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43605191969575696, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1697442546620355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8911636289288072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9089929922805349, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.979164746442755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8654129729611478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8350400168007115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0251070440724543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5380292369424562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8685175574502351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.810156748884906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.700557344076436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4152209078854208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19446530166805992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9043741265480634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39255507053276184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.014892468620344879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04604889729778838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1697442546620355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8911636289288072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6061822283984213, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22366653506541356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.888507254066937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5902893248904912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8350400168007115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3811638412823446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8685175574502351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2060547538408697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.700557344076436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.783562793823541, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19446530166805992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6088417226425864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6997492145686692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06560247072655381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.014892468620344879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04604889729778838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8580436680810729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6749138798532046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9089929922805349, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.995490129184417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5902893248904912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8350400168007115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7866651171873043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5648128323342905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0697421578936126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8685175574502351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.810156748884906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.700557344076436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3282720378973716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5092140893822426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.971255705934369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06560247072655381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32937645057966874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04604889729778838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1697442546620355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8911636289288072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9089929922805349, enabled: true}
species:
  - id: 53
    best_fitness: 10
    last_improved: 67
    created: 40
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910]
    representative:
      id: 9806
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.08589337553034268, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.497478026051648, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7902474225934384, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.8228616841692333, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5512460842578717, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7787058355128291, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6007114615955889, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3719036797963378, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5627436486466146, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2533475303260742, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.08385379339011538, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.118887710928127, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.268030125262794, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8681551053575753, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6200807006773107, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5464513659789503, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.4858681799401074, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6626366221249856, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8795941434047589, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.160145043976052, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 85
    created: 80
    members: [9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9976, 9977, 9983, 9984, 9985, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994]
    representative:
      id: 9813
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.795004463087344, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.019866657453789, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5304405800653789, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6783773701173395, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4105259885900847, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3022045845262514, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5342747284893368, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.420183539145495, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.1891934856235945, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.6817623468175142, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.598443404600381, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.1499680437375625, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.582032003193905, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3510871266719935, enabled: true}
  - id: 105
    best_fitness: 9.536092717144694
    last_improved: 97
    created: 80
    members: [9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9978, 9979]
    representative:
      id: 9833
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3933681147267603, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 6.292388497904782, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.14523992778056763, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.7295495375430634, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4303389634671628, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.031076924219613, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5691619903298886, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9020907763712972, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.8292414163453405, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7152921534827095, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9215907714833723, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0006249477843654, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3208985894866114, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7161941583060778, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0288121140933697, enabled: true}
  - id: 106
    best_fitness: 10
    last_improved: 85
    created: 80
    members: [9943, 9944, 9946, 9947, 9948, 9949]
    representative:
      id: 9838
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.882270258316185, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.542048336632477, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5985293003117775, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1498216957471108, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.0791968686094164, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5042903366528881, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.2306031480308994, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7987843007709503, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6433063466113811, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3876222250678011, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6439811903675964, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6355580443245216, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.788898470976672, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2931100253406058, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3522459743713693, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.361852754500627, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.18204342018055875, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4761326856703256, enabled: true}
  - id: 110
    best_fitness: 6.9754112119746665
    last_improved: 95
    created: 82
    members: [9950, 9951, 9952, 9954, 9955, 9956]
    representative:
      id: 9857
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9502018162931808, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.448378653434073, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7474178515563256, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.7229709947659857, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7274681214867154, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.12769045723761907, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.22455220438746343, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7938042970229091, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.40759278135432875, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8297836344116462, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.27783911500597436, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8187241154603866, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9469796635401839, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6055049370760786, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.4348679285889583, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.23674022495792907, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.226018986551325, enabled: true}
  - id: 123
    best_fitness: 10
    last_improved: 96
    created: 92
    members: [9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966]
    representative:
      id: 9866
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.042339159926432224, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7071373127221965, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 6.0104827302191115, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4737983575335113, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.09724948982147819, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7553829330985058, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7080207698049109, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.23648622395401733, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.20970246817687688, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5238414272697125, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5614637665150553, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7378259788404776, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.6259148871111582, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8111257289016751, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.9079337641006764, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1975701437539714, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.0187305605897804, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8785133919915737, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.47686134568193717, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7536655867699853, enabled: true}
  - id: 125
    best_fitness: 10
    last_improved: 96
    created: 93
    members: [9968, 9969, 9971, 9972, 9973, 9981, 9982, 9995, 9996, 9997, 9998]
    representative:
      id: 9878
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5964779258776517, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.064137249699342, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.2843800267238974, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.08334241195064557, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.112372635058481, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8685175574502351, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.5140978138348844, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4154297748882199, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.19446530166805992, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6088417226425864, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8810960693174192, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.25159159368794626, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.2631369681978204, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7086247099914174, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1258798301392214, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8563971204519834, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3805474297546423, enabled: true}
  - id: 131
    best_fitness: 2.0999280785965437
    last_improved: 97
    created: 97
    members: [9986]
    representative:
      id: 9822
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.695266209563935, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.164077525709162, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.293946260827254, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7766425952537261, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.15345775239045428, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.9231045792452919, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0337631836211243, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5894998876542323, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0045705818091373, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8972543677549698, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4484181520906597, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6979068905969734, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5160878058559042, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4068633545462639, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.9806589737264866, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.666319022488729, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6924410716879532, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4912801009395031, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.362209785305742, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3954496167781065, enabled: true}
  - id: 132
    best_fitness: 1.563215409047266
    last_improved: 97
    created: 97
    members: [9980]
    representative:
      id: 9829
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3404971665818976, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2955388600703603, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2861895648307964, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4097611086965922, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.167314501816955, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8450658149996448, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8519369929223832, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.911799268373815, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2113896956946661, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3350158651447186, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7489756897766222, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.22411758650321378, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4645351565645983, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.41122917048335617, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2676963553399496, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3904627966395918, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9235013521802955, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.49059914678041905, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0041153861877623, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1635413986984096, enabled: true}
  - id: 133
    best_fitness: 10
    last_improved: 97
    created: 97
    members: [9967, 9970, 9974]
    representative:
      id: 9875
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5354687031618072, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.064137249699342, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.079381417262337, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2228551611849237, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9299460896558356, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.51881407505361, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1941271483115248, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7186343233788685, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.8310963078767544, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.552326989359726, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.03094577499876, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9249654089326522, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.21882877520302213, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.446728992080042, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6992458874555049, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8271314717441354, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.30068422563505115, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.46609907287749913, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7642904812391498, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3805474297546423, enabled: true}
  - id: 137
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9945]
    representative:
      id: 9945
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8247781572190679, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.347416758249149, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.359587772734569, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3010973787350195, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.853009778846918, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6996658996124216, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5808797186536785, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6925446857344661, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0245882753785334, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6747830217086412, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.9773795202288795, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8703830219968598, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.23255735538849448, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6319503890416748, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.7444654645020363, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.781031764400671, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.857421492539636, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.6491132366535362, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.31528982670783123, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8709407136278364, enabled: true}
  - id: 138
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9953]
    representative:
      id: 9953
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2597760228971981, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.2513719603612772, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2851675121129309, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.0017995964711846, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7274681214867154, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9830797153415848, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9431753999482675, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2636026721131559, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.259397023126542, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7276999346500403, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.27783911500597436, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7111492368103987, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.21716281336499393, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.1968925028738213, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3215290983369852, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.836256803643356, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8521898417112304, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.12624863756100912, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9533783012137167, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3605217426967604, enabled: true}
  - id: 139
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9975]
    representative:
      id: 9975
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4332390366853973, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.3423821846517905, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.807972477642674, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3852114000714598, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9807588231909082, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.091479442219267, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.321512275738584, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.443065555569906, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9074981168571132, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7979930822245453, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7110629997978005, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7936318586066236, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.02542363844876061, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1057290708300629, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.41078347425646833, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.34978768259605364, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.414109974647303, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8329860696851665, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.06292534617889659, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.494499769629833, enabled: true}
  - id: 140
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9999]
    representative:
      id: 9999
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.697505336006933, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.995490129184417, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5902893248904912, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8350400168007115, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7866651171873043, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5648128323342905, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.0697421578936126, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8685175574502351, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.810156748884906, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.700557344076436, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.3282720378973716, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5092140893822426, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.971255705934369, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8879372679398022, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.06560247072655381, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.32937645057966874, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.04604889729778838, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1697442546620355, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8911636289288072, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9089929922805349, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 318
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45549978664454727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11648892758640583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02344116812096586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.550467692567751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8836457049589579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.608335278971674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37448177024928353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.262086824409489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24465603029897842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36533242745026984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11132362994651457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13819322444789006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1635697225690771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3847148720792481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34037507194934113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.017501372883495125, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9622692124523813, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7964667052782983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2715808090300613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17670022037887967, enabled: true}
history:
  - [0, 1.9022711387406583, 0.024234356635199173, 0.19574262548106047, 0, 66, 4, 6, 20, 0]
  - [1, 5.434166356439354, 0.13632208813058383, 0.6171748945563846, 0, 165, 7, 6, 20, 0]
  - [2, 6.909509118630157, 0.37867268903168416, 1.0440835799676598, 0, 292, 4, 6, 20, 0]
  - [3, 10, 1.2011827176162764, 2.163089823007073, 0, 318, 4, 6, 20, 0]
  - [4, 10, 2.0266676678257287, 3.018646804097423, 0, 400, 6, 6, 20, 0]
  - [5, 10, 1.9251907011526894, 2.5133240356966717, 0, 500, 4, 6, 20, 0]
  - [6, 10, 2.0002805056299438, 2.385393497708695, 0, 600, 4, 6, 20, 0]
  - [7, 10, 2.2010085007538898, 2.9271091353629597, 0, 700, 7, 6, 20, 0]
  - [8, 10, 2.4818035721073124, 2.9401600274958115, 0, 800, 8, 6, 20, 0]
  - [9, 10, 2.225960523993215, 2.6980780561065614, 0, 900, 6, 6, 20, 0]
  - [10, 10, 2.3087397422152565, 2.7141938388462967, 0, 1000, 7, 6, 20, 0]
  - [11, 10, 2.860860118399777, 3.38612680775197, 0, 1100, 8, 6, 20, 0]
  - [12, 10, 2.7616145067221742, 3.428314901589153, 0, 1200, 10, 6, 20, 0]
  - [13, 10, 3.4250534786563414, 3.5984066992754413, 0, 1300, 10, 6, 20, 0]
  - [14, 10, 2.5985039297506627, 3.0131434505617207, 0, 1400, 9, 6, 20, 0]
  - [15, 10, 2.955476311673073, 3.0856913631690057, 0, 1500, 8, 6, 20, 0]
  - [16, 10, 2.5359576974091715, 3.0585290301305297, 0, 1606, 7, 6, 20, 0]
  - [17, 10, 3.212309949801893, 3.234017606790039, 0, 1700, 9, 6, 20, 0]
  - [18, 10, 3.0445477762662363, 3.4178543706568925, 0, 1800, 9, 6, 20, 0]
  - [19, 10, 2.566732354817424, 3.1784707428680448, 0, 1900, 9, 6, 20, 0]
  - [20, 10, 2.8713997010494268, 3.160479789338698, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 2.2715741727024685, 2.73294026731438, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 2.744269278682672, 2.618833755373068, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 2.7889382489468564, 3.114630854642416, 0, 2300, 11, 6, 20, 0]
  - [24, 10, 2.9632901856178204, 3.1904282824524928, 0, 2400, 10, 6, 20, 0]
  - [25, 10, 3.0895209410711484, 3.4575182792876507, 0, 2500, 10, 6, 20.01, 0.01]
  - [26, 10, 2.656042298873929, 3.220874565195983, 0, 2600, 9, 6, 20, 0]
  - [27, 10, 2.6124813516499574, 2.9192961078379107, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 3.1968378846655074, 3.355832630553377, 0, 2800, 10, 6, 20, 0]
  - [29, 10, 2.8845843658502868, 3.2436670203156224, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 2.7018747402810828, 3.070821945228586, 0, 3000, 10, 6, 20, 0]
  - [31, 10, 2.8595219709872106, 2.97109921541178, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 3.0789911017052636, 2.9964095140585973, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 2.3294423145265726, 2.7992478038567477, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 2.811952657366809, 3.3302079859685607, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 2.77450744716024, 3.0080602593967174, 0, 3500, 7, 6, 20.01, 0.01]
  - [36, 10, 2.6984580270373066, 3.2096157143964077, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 2.248768034536577, 2.7691139216183775, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 2.528541434739598, 3.0597915196093277, 0, 3800, 4, 6, 20, 0]
  - [39, 10, 2.728738210880831, 3.3031975735389363, 0, 3900, 5, 6, 20.02, 0.02]
  - [40, 10, 2.673055570026683, 3.183904708877176, 0, 4000, 7, 6, 20.01, 0.01]
  - [41, 10, 2.540410691869499, 2.8249933580801914, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 2.7583876439152384, 2.9044885406140204, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 2.8055844870197375, 3.19083692845378, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 2.527518014508978, 2.9566219057632486, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 2.1957625600340576, 2.8805392949540773, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 2.4179284910935674, 2.8598008577955043, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 3.037331389963548, 3.056079903973266, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 3.0565802742093626, 3.0717453349298074, 0, 4800, 9, 6, 20, 0]
  - [49, 10, 3.173632548622413, 3.1320220027190078, 0, 4900, 9, 6, 20, 0]
  - [50, 10, 3.1187946040634262, 3.0626599420361047, 0, 5000, 8, 6, 20.01, 0.01]
  - [51, 10, 3.1301167037717024, 3.2469530166752265, 0, 5111, 8, 6, 20, 0]
  - [52, 10, 2.6800348533807896, 3.1487251775618827, 0, 5200, 8, 6, 20.01, 0.01]
  - [53, 10, 2.635477575599424, 3.0688048108255135, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 2.7665547878819274, 3.110989709596083, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 2.7968266830869744, 3.145772240114221, 0, 5500, 8, 6, 20, 0]
  - [56, 10, 3.4117124775948007, 3.3562209874173528, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 3.2590174514964407, 3.4149167141456678, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 2.6882869240125418, 3.0502358396384013, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 2.7546082701209804, 3.1488173714215497, 0, 5900, 11, 6, 20, 0]
  - [60, 10, 2.7271637278526804, 2.9850466222141843, 0, 6000, 10, 6, 20, 0]
  - [61, 10, 3.2825715409505682, 3.4068111115859, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 2.6721605789452587, 3.069001781993251, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 2.9871062180992, 3.3003263336038313, 0, 6300, 10, 6, 20.01, 0.01]
  - [64, 10, 2.8117764900915394, 2.9853152903139772, 0, 6400, 13, 6, 20, 0]
  - [65, 10, 2.9266582801623495, 3.084008443162242, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 2.495784249029146, 3.074546629096516, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 3.1516053891207694, 3.3659314181361517, 0, 6700, 9, 6, 20, 0]
  - [68, 10, 3.198853752833712, 3.233608266081422, 0, 6800, 11, 6, 20, 0]
  - [69, 10, 3.264004703596392, 3.2967840188151016, 0, 6900, 11, 6, 20, 0]
  - [70, 10, 3.149378114231175, 3.2559922728844306, 0, 7000, 11, 6, 20, 0]
  - [71, 10, 3.0626496352263968, 3.386237643399403, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 3.3048735673778866, 3.4182981144205513, 0, 7200, 13, 6, 20, 0]
  - [73, 10, 3.7535090182540682, 3.6822264840942327, 0, 7313, 12, 6, 20, 0]
  - [74, 10, 3.396926841901161, 3.4281567698448616, 0, 7400, 12, 6, 20, 0]
  - [75, 10, 3.6574709817146696, 3.3295759370045332, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 3.5691366859069076, 3.6101625548599356, 0, 7600, 12, 6, 20, 0]
  - [77, 10, 3.4375739767746696, 3.4887697533545854, 0, 7700, 14, 6, 20, 0]
  - [78, 10, 3.36838183767896, 3.5746911590704507, 0, 7800, 12, 6, 20, 0]
  - [79, 10, 3.379691091764082, 3.5665861210865706, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 3.556022277673729, 3.541506579568381, 0, 8000, 13, 6, 20, 0]
  - [81, 10, 3.666789764241364, 3.816245306328003, 0, 8100, 13, 6, 20, 0]
  - [82, 10, 3.414378549395638, 3.7440817256356644, 0, 8200, 17, 6, 20.01, 0.01]
  - [83, 10, 3.1255098429424852, 3.461010064164908, 0, 8300, 11, 6, 19.99, 0]
  - [84, 10, 3.167796368591096, 3.3180162436693528, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 2.8748740830271267, 3.4529152303640083, 0, 8500, 11, 6, 20, 0]
  - [86, 10, 3.200735507829462, 3.485249596176318, 0, 8600, 12, 6, 20, 0]
  - [87, 10, 3.006460322831941, 3.2788802968018564, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 2.9131307126701724, 3.4059854222162205, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 3.07642475106515, 3.5750206155357382, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 2.8836052436025175, 3.285855101746036, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 3.1927834085289755, 3.420006492613957, 0, 9100, 13, 6, 20, 0]
  - [92, 10, 3.101782152876622, 3.2797063253387164, 0, 9200, 14, 6, 20, 0]
  - [93, 10, 2.993728032523921, 3.3550368131813757, 0, 9300, 14, 6, 20.01, 0.01]
  - [94, 10, 2.3955882544315217, 2.8600649341115703, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 3.008770048804705, 3.0497837563708092, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 2.8521821577665754, 3.2812031600722786, 0, 9600, 11, 6, 20, 0]
  - [97, 10, 2.807990228132394, 3.2457043632695077, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 2.825313583819347, 3.297975700895168, 0, 9800, 13, 6, 20, 0]
# checksum fnv1a64 c3f863ea83cc7e62
