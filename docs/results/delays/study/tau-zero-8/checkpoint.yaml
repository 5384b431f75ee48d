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

rng: 625816181192312342 4618382978232542809 10668402649279839717 12791464607962252095 12384590441598367230 6071207755886168319 11514451571952921265 9446826240424467914 16072442178717595565 10537578405234065348 6103880812807774053 17985133533348772516 2678345482174392825 10456210316998263245 1683296880173902363 15718243763203145011 15003386177144167376 12645009134095189138 8936497855613232316 14976759187423696598 5048984447448574255 591804506901953633 3879508906289819475 15093479857370820027 7874631407724764432 1416448231959743942 8691782218166615082 9476389130107077472 1971543862509034241 16343851378064175734 2248232697995325406 9780203594346887855 17544002154601764137 17754181004724823212 1964229389628130399 3772086716852361339 81990851141984560 4728983674176609381 7152542108264630231 4966167616134176075 7780116169842983471 1217430907000332105 774418576875345 14768200666826183976 2834959777118805423 16921809233820569253 14697576607663420468 12240159679962623668 6025532696599757606 11185089016427370332 3770592488741413966 16606255182665085342 2751581997998547217 8107237459689196716 173414156404448813 12951625105838014368 16241530132745514150 3566330680595718367 12530982635463804521 14495689500311956958 11506483240606180014 8645098998933984189 18109932897646647572 7896110066126934520 4811992518530020862 16753219515542364524 7404412052579080731 4965217900454791161 7151019831392375510 15678074740915388491 11300316114345177270 15186923477359257795 13291694585359685422 11621292112138039353 16074835822282390750 16243569735579826290 13386165102423583409 6616728254993482947 4251534212288997350 17573466256918474067 10307954484286239865 5050112661084748661 9213413160963007681 3184170646349620386 8107947181659587208 4231372013013661582 17710726269496350601 8256950855058279355 9682386658646971864 3031462196853026277 2379096273527230945 17311479037537578122 16866880177926389272 4836675469221764075 8802146463671757894 10731914548387017842 17581135656148224043 3081260500761019641 17835881907079527972 12956319249398255284 15657514104402777348 13230014882325582278 15107991861325081214 5811570314324848566 99062454650195815 5502825086396893962 2725635466171001594 11432993982348102870 12790801176767960726 12773126050664555630 2209901764308524958 11536160943136496985 12179450500951069469 10310882806479110208 748150542614771939 10397245396889089287 13621293841187489129 10471809123790645524 13346047060111538831 3174350833424530675 13321342825090327694 7017540297769911975 8673630885456106575 3405987905666263715 15695220084517273010 835320701450744893 9787359232997491238 11310202146203131886 17748577015237788154 1920439530148519462 16970603256308920034 2971649858066429495 16875318759739513734 4191721467908272553 4496360619164495581 15817899769577562741 8240372427043223012 14136336749310564983 13737409487126804624 7397249849903204555 7842201944339083328 16793229039075005909 9179131434900678587 3946439853299609160 13774336490904748484 17347830346612619794 3270370941943645698 14885727583518208388 14028016629712737392 11475884048042154103 11931088791762609177 14246876538020992452 12756634815771876568 17692411470338430130 9669305554036300621 6766718426556929607 2834601606042741332 1731996776574020534 3545470524488359931 2947504268321475601 17026998533025872246 10061130766116002702 10486599575782372189 18345229577877753612 12385929643038113959 17239526376242832029 10327507026786761455 6539687303621148854 17263337748128049838 18252208735265782849 10160593644677714355 1747654590601276044 203605833026527422 16551214065894573826 16452161780050990014 16085445348544150991 6929557946032211321 4223816708954620676 1812179911851200134 7015862120079029371 11996322351344054821 11178806332055189012 18203502927118627122 7932631391039785963 980128568145090077 9220551984605132833 18365444825528479323 14486672357732955649 459210217939391178 12304305781168695453 16625037487168897936 18217192777716331410 834483337198807020 3984042198679773108 2523739708013750901 2662039756499370283 11210282965396664104 748006054430214208 12955235311409550864 14283197623552849465 3245276267340194738 18038976892459179501 16012707661798123386 6119016069616513403 11324969881099978539 15909073928170694792 6911243400415109123 13215829593202927937 2025281190498583063 12986346373754488830 8810909398390139455 905067527611038410 2802082084017353847 13707894231438500557 14741430690610420889 6076248676266246299 5738498146127457832 8188043542002828211 6803998846945589261 8120818677950110355 10123164898218010889 8531993689752158366 9604226207102319552 13997270349591674209 13518841654599722490 1142198336874493065 11848139700601886594 15380369221457846073 1942176415702229461 1734114735731879654 17296123039819658035 3092996496101682445 3765132456231285611 7250692692751982930 13160318606133704701 1061481291499879771 12268980391130082258 4578097662409824817 1860702297644001632 10397621698795122201 269182372406783508 14322170047310167647 2823270144580306092 4879208432735970681 14877361569643193580 20457016740003278 15558803062781813764 16169622095547314107 2797520612745276594 13580276514394846934 15467470579254361847 14091302048167975321 4506718580460228911 1876876742682162654 5321565177372029166 9101843358648457496 8565083064886018133 15759172165949780040 11330810062231470174 3641348334313211627 13605675524503371748 3640980906627551066 7843334131153614576 16889505817168613759 3375574355315004161 11557854359056179684 12704975841594289186 4752541778290158846 7760695109994877115 7661992694166981424 14586509683737344375 5606184943073413400 4429050651435033470 7479034595922154794 12052702707560736120 1312019151152622214 5064220232562595477 5023185790713942648 11761244393344791101 13941066266971681651 12837026478784183238 9394183883105346104 2295655846318783824 1209816220663819545 8161133598618909580 9864431847315813694 11032976634089228703 8927325256443611883 4685676912701917931 13309255421207820635 14836953335012628637 15608947501608913262 2456614794027140959 9156083913218976538 15137883140514568065 784989916327485333 6165325011286644742 4772562225760488388 17999585757687908190 4513419263895975687 3777618477640226397 9341163813722546807 11924178592052282043 15144529349674486967 16012342795159100873 9942696068686821907 13651957730634831342 13147277162803440868 17453068693230478043 1763042485247359424 2412879218662424730 5895710112551564620 119
next_genome_id: 10100
next_species_id: 208
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 12, 26], [9, 5, 21], [10, 8, 23], [11, 7, 25], [12, 5, 27], [13, 8, 29], [14, 6, 31]]
  splits: [[0, 6, 14], [0, 7, 11], [1, 5, 9], [2, 8, 13], [4, 5, 12], [4, 8, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.732433682381102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8867522861487709, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40979182553321936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4266643045058407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.572031229004365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2066853133644044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.521972737041818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.2323669434209075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.247337181114848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8044065683026549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2125436640143694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3830453684262392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8626383148169854, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.337391503351384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9533680333663703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5040637217143753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2803440834536068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5889544249037083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.586204325615799, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.621573327205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8625410991268815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4937710346809037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19249425180202717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.195005151243663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.658508825034084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5669767641339921, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7353963049218619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4116658114958688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2773615373759655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9224136606067977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8419315423834057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.381525826215852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9642504623594759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7809612386300621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5918930466546246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.658508825034084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2347062286349693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5190552593473704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8323358721744238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0126868054016807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4274740478749327, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.915142496383197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012491527861615115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.348007163770358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.872511611277898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.008662260818106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.550542198560979, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6136300202331066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.012382605651791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3558756257516928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9655077578244464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.040015334387513146, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9224136606067977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.120747449430033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5376225289655436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8625410991268815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.109270174611157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5405968481654437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.195005151243663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1173537574775378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0784052405627254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8080094234433052, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7444329316553233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7353963049218619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4116658114958688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4758460077715982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8067571861839404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.652839173705156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2978492401636252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0793298050067115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7331003379608103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.79807670024607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1042703184668528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7809612386300621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.029316348784953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.338285057052675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5060092280084056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38053071108507097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4529862981742934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6758924000754941, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4758460077715982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3014903820338883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1780341119903546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0020388309736634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7364396903339732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3925654869519017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.029316348784953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3487908867685918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8708635474349422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03966296898543997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38053071108507097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7342686744999489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.697752177503691, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2590165561086044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.715883337892328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460335897720985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.669454079454634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.186036793135078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3128165272056505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7019763009084532, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.411215380478898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7453607086246945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3800375607515195, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2640605835305463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5573475442528504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.306278228119555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9197966611476827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27764312041824724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8727084015432777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9631665137078707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14410464574519422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3662197926563191, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20177515875694108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5346703534452496, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.006236808684537243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1061834398426127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5177927323878198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.919028744245509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6486070160201867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.767982694283918, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3065429066890231, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8094164259494876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05293095945288778, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5959005206338769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15509578696735105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35580021837234166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5177927323878198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3706019332759656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38790554021628115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.919028744245509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3481860463013273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4362862815757842, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5645649093409955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.2323669434209075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7318880327066264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04565742704724196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0613047600111765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1320479615864978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.388944015423046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0801121555592994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0802895193108917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6223179738109907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7427711728770472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10573927781935313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1106621159812438, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4326728279013494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1046127046664191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.022106801060415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3800375607515195, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7871125089231903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0613047600111765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.592086659605021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4997183848102937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3050256453518725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8727084015432777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8222663172243467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3527296525855756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3099979902781999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5277069199227171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4326728279013494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1046127046664191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05447842924105051, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5140545227599491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.319876058800612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0256940939013997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.896003674048512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8998345430723473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3128165272056505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7427711728770472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7011000549613426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.162275563314241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5004048463341617, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.040015334387513146, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.915142496383197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3383332406990638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2990755181273177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8632804261995024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.348007163770358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.872511611277898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3639746067168854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6543330350234311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5396578246873682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5224627799904995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9655077578244464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0742223186262416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.323336252918085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2978492401636252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.381525826215852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9642504623594759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1042703184668528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8910326926962067, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.029316348784953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2347062286349693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5190552593473704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5035923241500293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38053071108507097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5236066276252407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6608194143052868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.120747449430033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0125925770139244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2361816987286676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.44976591732099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8251844679829912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2008812366744728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07828992174470628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3029559595201734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.0281464733357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5292085562906697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6380831565946903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.149248491508117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8770024622042083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.2323669434209075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8923012122310693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3623453096599754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2711317958912391, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.864969636137157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17172091158009492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.16529639405297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7617812564337043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.000196273768799049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0470501441363305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.572031229004365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3708844018469777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.221081351488523, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.061666834775153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3892192709055173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1551692614770381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5474578284811549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9377442264176707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8970445307336647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.034795849402176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7464233173431749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932844906993192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5618572093293888, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0737619350728214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6526060893190269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1663568654600849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5735157742897925, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1907859274320702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8970445307336647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5040637217143753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0482076558701652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932844906993192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2356076965203277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6526060893190269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3587396336396609, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.636621825102756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.222285657890498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.107754094641598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.186036793135078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3487908867685918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7427711728770472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9249119529581695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3800375607515195, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.200670998059152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9224136606067977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8067571861839404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3298479039511804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.369409858199884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8848737044110884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408491280032664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.194162240096103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.248375897940458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.195005151243663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.198348130118601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4529862981742934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2617338504358082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5191892125668527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4238063949323562, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.120747449430033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03282391494419512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.794014712272027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0312226409442835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.44976591732099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2533194909116636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7857139923642963, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.071768290904561, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.378634338248434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5710895228666353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11942645841076205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.222285657890498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.868441347839351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5731510138635254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.957462466588079, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8952307391877823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09627708823659187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8916653147067249, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9910521172273172, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7995533640636593, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4758460077715982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.222285657890498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.381525826215852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.1533299260338685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6945535115660404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9965370853148148, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8972879733403664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03966296898543997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38053071108507097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.16453363767278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9945790311189602, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.489359816310199, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09837900250746351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09929940818201566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2341789066302935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.549232605785473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4470487259775942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2356076965203277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.700380926672352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.091363701945688, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5082772254424803, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2338078705672118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.222285657890498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0793298050067115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.868441347839351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7456869312048098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.107754094641598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7642327866432919, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.538008816214581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7995533640636593, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3591540370079709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32052162680176965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5878782062780115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.772954858713132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3718786184124951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6688806564628402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4554994477079037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6215598342926998, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17363464984477583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5959005206338769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0502721649650445, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.489359816310199, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09837900250746351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0584132265391681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5040637217143753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9970490290250716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9094789809820123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04007531592319005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.700380926672352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3268433973693157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4898386630706366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5735157742897925, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.915142496383197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4595025785815878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0216423269996864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6072957953251548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.151873346905664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9525885647067485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.872511611277898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.459491957246048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.521972737041818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.2323669434209075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6543330350234311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5224627799904995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2130181138923415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.510944445312685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09837900250746351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1320479615864978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.388944015423046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.318665606118227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9094789809820123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5618022080780614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0465312242014115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3800375607515195, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2008339025446251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04338305811407964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1859567339268553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.133144867253343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4077057637297314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6474452863630349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0593004276574622, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3892192709055173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7996263830084949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22460803290990083, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43004309304525135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1711081939349284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.222285657890498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.868441347839351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.312726178678373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6048647305145342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9660267348958342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.045797587450797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3527296525855756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7995533640636593, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5038569858540871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3577538659522785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49281670796317456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3514630105563466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36754505183762043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5892563074385522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8970445307336647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5040637217143753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5405968481654437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13653277373791928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932844906993192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9604495101013972, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15030295173429528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6526060893190269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5735157742897925, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25867659256238845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6229961027378104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7321625831827456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.868441347839351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4374746836443313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4691171286752573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3487908867685918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03966296898543997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3581883589525163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9134173330444186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19926729566130583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4548025211102384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28713384386098173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1538042100433974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.295171766793066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0421476040191773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3562991579079249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2656302267006445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7996263830084949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7532263014338312, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30035506650332167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2978492401636252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3228193289576256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9642504623594759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34508721125419917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8312119417580075, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.864398304363712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2347062286349693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38053071108507097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4755620881131932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7996263830084949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.881446098509163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6691200243426774, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4406581570714094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.919028744245509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40069749642713803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7007803773242587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.1159592310843705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.420294884886483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2578311025750475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8916653147067249, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9556406250571058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7871125089231903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.307662258428802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.592086659605021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4997183848102937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6624130463801987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8222663172243467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6283845821509396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1430434392773584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.040885911450733836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19926729566130583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1538042100433974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6118204800050546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6474452863630349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7903389411806696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32649043403442835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34493696902754545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1915591339705003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6526060893190269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6934178667117826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5735157742897925, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4241213717231447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19926729566130583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5670425235307595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.820684143218899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.689637244370398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1590823253735225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6474452863630349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.295171766793066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.157779121504022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4604575970509557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7996263830084949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7830251265022778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1236095546591691, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.915142496383197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9224136606067977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2490789647322833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.392388490943758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2990755181273177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408491280032664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.348007163770358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.195005151243663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6370293236582394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08344857633581258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.041099204498213915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1468182379664389, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1613298152757634, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7864108044061442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1859567339268553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.133144867253343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.000196273768799049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7063997218839901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6712946912045632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2743195393689706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8894688648788762, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7076385895614545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1067555732228787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5844212103153653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.10177405864771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1565138902590077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0709304658616658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4749166609361637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5305444265466697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.763089924956646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9655077578244464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.040015334387513146, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24308260172451782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3675703331626656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5667168316776143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2680960785025746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4443880420294466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.489359816310199, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1228853936362326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.08211471193815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8981556848145427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.919028744245509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9094789809820123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.434493680223887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8865440004548751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.051858242045288, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8916653147067249, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5082772254424803, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.718206637752417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46197043444893826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3577538659522785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6520156228737541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.689637244370398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.10177405864771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1565138902590077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2907159597089106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0709304658616658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.008662260818106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09728960223863076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6570660704765054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1830709365824044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.229553203913292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7004476050989453, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9224136606067977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6088474983624725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23271070877978017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.21614187172965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.572031229004365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.195005151243663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4185641016314487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.2323669434209075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.058282066026867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6042439368481056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11443622230013059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.45420104710304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3670410650072061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8867522861487709, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3878835152882202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0689897396137527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.010376000777837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2515433887200706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.29486930075094353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1706214762711904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8754898648270495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5346703534452496, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.054754153679033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2990755181273177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2805138950008237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9069720213966885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04701025785429769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8587797829311996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3445506633441944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.101120944600545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6543330350234311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6756690767408385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.288551092230497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3798268548850832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6272064987430965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1220068825890266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6088474983624725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40979182553321936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0689897396137527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.572031229004365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.521972737041818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.2323669434209075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.764801290010484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1636186693406927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04338305811407964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1859567339268553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.133144867253343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.10177405864771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27764312041824724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3708844018469777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0709304658616658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.305199153956292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4749166609361637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27451226230362813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1739394469708622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22460803290990083, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19926729566130583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3447206976850863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6118204800050546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6474452863630349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.182225775560706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7795035775937293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7996263830084949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.009529684515723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6691200243426774, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2605838395098132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1061834398426127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5177927323878198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0710811127829682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.919028744245509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7278946961956514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9397298774616902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4054981232959426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6433136921789969, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8916653147067249, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.385653873489765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.131583732873414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1896109926992768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9651341181608438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4279744091408305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.7175986646585706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5032066358504264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1430434392773584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5202969554728945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7192263612114513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41987420440431844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3014903820338883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.381525826215852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9642504623594759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.487177991972375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7809612386300621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.029316348784953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.5425930203591385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3280082729422291, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5190552593473704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6061604020430587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.162275563314241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9655077578244464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.040015334387513146, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2861635667819256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04338305811407964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2856329503251078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1575840143739486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.000196273768799049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0689897396137527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7063997218839901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.7787163710543408, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3892192709055173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6053152717880375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6840736737995216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12123194433630469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1450039303304314, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.521057080609867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3014903820338883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4668608038997215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9406978100377517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9642504623594759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9998179950566304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0570766084626981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3188968211757617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4704496453918957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7871125089231903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5417956232841394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.592086659605021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4997183848102937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.680240790952311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.141782695345303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8222663172243467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3527296525855756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1430434392773584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3809143691582816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16212762542503212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3312913074385633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6088474983624725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40979182553321936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.868441347839351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.312726178678373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2265122363391423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.521972737041818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.659555043589626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3487908867685918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0944741267629907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6159241378712023, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7979653598526776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4003887478011596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4923991950668356, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4758460077715982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6578154665248106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3014903820338883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2142114027122353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.454553586719349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5465913507935847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8770024622042083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.767982694283918, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1378749356986395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5190552593473704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8128705165047174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9439499132542519, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1061834398426127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5177927323878198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0793298050067115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9452782824770914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1345251539368102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0364336050922778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3818278299248452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23026298191380856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8662318959390803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6192690516325365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1226205905369717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26154378749540386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6456885494303445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9652050932079543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1556841964720173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.761235267379366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05118544887740086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6526060893190269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22460803290990083, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09837900250746351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3414622914998386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8770024622042083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2356076965203277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5959005206338769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15762625661409035, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8067571861839404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8352587689222644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9873913770430642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0793298050067115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9452782824770914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.023145890214254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7915313428483932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669952936925758, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4342590879009416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27125409449973825, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5191892125668527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04338305811407964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1859567339268553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7289538606683947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.000196273768799049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5050935388132065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3892192709055173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7427711728770472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05118544887740086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7088222941224633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4470429349427846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22460803290990083, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8607736551149676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3591540370079709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.910696251399046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3128075597174195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1044612156565186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4008547211820168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2356076965203277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0946307095097754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7122283811856036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0306560415798114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6852697173769793, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5140545227599491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3430692612373227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49232741299864263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2327472716107792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6581951220301914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1565138902590077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13024885237854517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932844906993192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.093977376043028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7439369446096673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.214546628704364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.162275563314241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7267717921263503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7483481545337214, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7535303835064036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5889398032082096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.592086659605021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4997183848102937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.44976591732099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.585820928039333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41710574843109716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3527296525855756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1430434392773584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08707983619900592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21190993724355356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3489608765118031, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23089212226252465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5529734549503336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4315555990843294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.689637244370398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8552509130013825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551249662834283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.295171766793066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7194336741590779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4604575970509557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.229553203913292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6996395547441527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2238135416004194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8067571861839404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7294677133541773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0596410607036653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9452782824770914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.312726178678373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.24914925652925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6945535115660404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3487908867685918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4849263396630779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4529862981742934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37204125434738455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2861635667819256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7864108044061442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276314155136009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2978492401636252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.381525826215852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7513928732944101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7920454277242273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1042703184668528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3708844018469777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2347062286349693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4776666843696624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38053071108507097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1739394469708622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22460803290990083, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4758460077715982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23089212226252465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9030842107690931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6520156228737541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2361816987286676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1118308144599753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5405968481654437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8587354631721482, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28960217790662623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4214939179759492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09488472720088115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4604575970509557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.229553203913292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4635531278942288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3577538659522785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49281670796317456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9094497140654083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8970445307336647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2975642031250136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8206087509628928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8624500898625902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36754505183762043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6526060893190269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7892724007009033, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.915142496383197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3746298774977272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.120747449430033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41045827558027403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2361816987286676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.44976591732099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.264323559236425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27764312041824724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707598716345547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3011203774533522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.008662260818106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5292085562906697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6380831565946903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.162275563314241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6282776715591725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.040015334387513146, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4241213717231447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18511255573687374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0050278900056187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6520156228737541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.689637244370398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8376474586308662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.295171766793066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20850851659748781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7194336741590779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6780129174389833, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.229553203913292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9291126539054813, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360119417816953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23089212226252465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0750942402660955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6520156228737541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.689637244370398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.295171766793066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9781384373624458, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7194336741590779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4604575970509557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.643635801609176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6013609720230242, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23089212226252465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3577538659522785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44152253247296436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6520156228737541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8606327526472786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3916364387047473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.295171766793066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4564775723694368, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7194336741590779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4604575970509557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9296702306216444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8314710802718179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41429929662259324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7525950997240795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.969284099260045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.048807505418184016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6169611899270504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24934412300000397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5140545227599491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8498882244944879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8375323361869311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.689637244370398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.10177405864771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.273129802660897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2347019816533005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.008662260818106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9655077578244464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.402761299246102, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1095053340781664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2232372887618033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.388944015423046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3622473085599884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.965327062727737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7581081201897065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.107754094641598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.186036793135078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4271308195297876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7427711728770472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0478707409919168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7171544903997609, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19926729566130583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27300996089664076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19760958836396986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6118204800050546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6281260854151554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5319487167821548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.192809061041497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33322491561172957, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47663594005182724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6556053455450483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6691200243426774, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8825285779765886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.23934883610883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3211817403353331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4767365856765418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7371420529752242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8463429611461866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7318880327066264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8916653147067249, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4250382968161095, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.035750357708524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8067571861839404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3417661198647849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.56774754108984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.499754204061771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3767429670162667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1750483555469613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0259091201125585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8002547513619152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4529862981742934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23026298191380856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5191892125668527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3586070901594111, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.220830657727806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3591540370079709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2978492401636252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0487542605974336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2374870253276167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0906235822157893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8770024622042083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0616680498728257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5967877261864714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.538392698051718, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5959005206338769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31610605121441837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2221080188902214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.021409539667792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13588172532911247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6526060893190269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5439218522706462, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.677276160881849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5836435676849334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1178392626239289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6088474983624725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5244191837024905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.044147538573048886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0689897396137527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7063997218839901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.521972737041818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.430856953736809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6096243577501992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1850183143232105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05118544887740086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2862956238197123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0831752947568036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1739394469708622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7936125464982944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3577538659522785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4997183848102937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8624500898625902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7537992198843722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3633418622821903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08073254140158781, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4758460077715982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8892126674239396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.56774754108984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2361816987286676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4196826156784337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.107754094641598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8983558454887721, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33012278549247404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.867152955685056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44428458203620913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6002936519891495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3546408662157043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2361816987286676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.44976591732099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8251844679829912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5405968481654437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07828992174470628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8822590307555962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5292085562906697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06397888776726166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6380831565946903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1243156971858121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5630089439206878, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3591540370079709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.106792606115067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8970445307336647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36723388503213805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.637644188979325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4547893822581424, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5384626361089666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04007531592319005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6526060893190269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5959005206338769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5860619180233384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.120747449430033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0793298050067115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.44976591732099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8251844679829912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8436428073886577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9842141775523827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6197476369653199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5292085562906697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7823423646628127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0630898767212638, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23026298191380856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5051788543080167, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4655027489515415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8727089787730198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.388944015423046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32051205104696523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.107754094641598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.186036793135078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3128165272056505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7427711728770472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.33798288908051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0478707409919168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3800375607515195, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3577538659522785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49281670796317456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1749004583379776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7170136852213265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.871343645451657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.7250093597222187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36754505183762043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.215178760025418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6146712897258135, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5892563074385522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5698578893645543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7945382169245162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8626676173226304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5177927323878198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8318765722382129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.919028744245509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8262239378309695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.514673767810287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8624500898625902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36754505183762043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39551208402759425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.041305098264570184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.35032434639006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5892563074385522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0199515483323095, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.504106791287141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3126715392544009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0613047600111765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18688637231330596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.592086659605021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4997183848102937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8682363633810791, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6816261247531088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5228172519888536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11715912670414963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3527296525855756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1430434392773584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5277069199227171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7128518177714258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4326728279013494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8673849721173137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
species:
  - id: 1
    best_fitness: 2.127491702562216
    last_improved: 85
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9912
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.751759915396576, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.34832935018617717, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.577150088861534, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4103980916061718, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.274219679919823, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.5286539209094485, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.353499085424489, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1049141725378608, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0583501169443554, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0505724020466838, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.4382122879070147, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.532260971612227, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.561593067061645, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2941275433126004, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8166195023750289, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1886716566675855, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9159261615736256, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7460524551087658, enabled: true}
champion:
  fitness: 2.127491702562216
  generation: 85
  genome:
    id: 8516
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
history:
  - [0, 0, 0, 0, 0, 0, 3, 6, 20, 0]
  - [1, 0, 0, 0, 0, 100, 6, 6, 20, 0]
  - [2, 0, 0, 0, 0, 200, 7, 6, 20, 0]
  - [3, 1.4457301018579312e-43, 1.445730101857931e-45, 1.438483288795518e-44, 0, 333, 7, 6, 20, 0]
  - [4, 1.4457301018579312e-43, 1.445730101857931e-45, 1.4384832887955185e-44, 0, 415, 8, 6, 20, 0]
  - [5, 1.4457301018579312e-43, 1.445730101857931e-45, 1.438483288795519e-44, 0, 500, 9, 6, 20, 0]
  - [6, 0.4653638036933314, 0.004653638036933314, 0.0463031138359016, 0, 696, 10, 6, 20, 0]
  - [7, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 700, 2, 6, 20, 0]
  - [8, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 800, 4, 6, 20.01, 0.01]
  - [9, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 900, 4, 6, 20, 0.07]
  - [10, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1000, 2, 6, 19.91, 0.02]
  - [11, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1100, 3, 6, 19.67, 0]
  - [12, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1200, 5, 6, 19.71, 0]
  - [13, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1300, 12, 6, 19.64, 0]
  - [14, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1400, 7, 6, 19.53, 0]
  - [15, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1500, 1, 6, 19.46, 0]
  - [16, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1600, 4, 6, 19.49, 0]
  - [17, 0.4653638036933314, 0.009307276073866628, 0.06515093251706632, 0, 1700, 4, 6, 19.52, 0]
  - [18, 0.4653638036933314, 0.009307276073866628, 0.06515093251706638, 0, 1800, 4, 6, 19.59, 0]
  - [19, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1900, 7, 6, 19.62, 0]
  - [20, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2000, 5, 6, 19.45, 0]
  - [21, 0.4653638036933314, 0.004653638036944218, 0.04630311383590056, 0, 2100, 8, 6, 19.38, 0]
  - [22, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2200, 8, 6, 19.45, 0]
  - [23, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2300, 5, 6, 19.43, 0]
  - [24, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2400, 5, 6, 19.47, 0]
  - [25, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2500, 4, 6, 19.53, 0]
  - [26, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2600, 6, 6, 19.57, 0]
  - [27, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2700, 7, 6, 19.42, 0]
  - [28, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2800, 7, 6, 19.36, 0]
  - [29, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2900, 6, 6, 19.34, 0]
  - [30, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3000, 8, 6, 19.33, 0]
  - [31, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3100, 8, 6, 19.29, 0]
  - [32, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3200, 5, 6, 19.25, 0.01]
  - [33, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3300, 4, 6, 19.3, 0]
  - [34, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3400, 1, 6, 19.37, 0.01]
  - [35, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3500, 3, 6, 19.36, 0]
  - [36, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3600, 8, 6, 19.24, 0]
  - [37, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3700, 6, 6, 19.39, 0]
  - [38, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3800, 7, 6, 19.35, 0]
  - [39, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3900, 7, 6, 19.29, 0]
  - [40, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4000, 6, 6, 19.3, 0]
  - [41, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4100, 9, 6, 19.35, 0]
  - [42, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4200, 5, 6, 19.4, 0]
  - [43, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4300, 6, 6, 19.48, 0]
  - [44, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4400, 8, 6, 19.37, 0]
  - [45, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4500, 4, 6, 19.57, 0]
  - [46, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4600, 4, 6, 19.56, 0]
  - [47, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4700, 9, 6, 19.76, 0.01]
  - [48, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4800, 4, 6, 19.63, 0]
  - [49, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4900, 3, 6, 19.69, 0]
  - [50, 0.4653638036933314, 0.0046536380369340356, 0.04630311383590141, 0, 5000, 2, 6, 19.61, 0.01]
  - [51, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5100, 7, 6, 19.61, 0]
  - [52, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5200, 5, 6, 19.99, 0]
  - [53, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5300, 6, 6, 20, 0]
  - [54, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5400, 7, 6, 20, 0]
  - [55, 0.4653638036933314, 0.004653639843993199, 0.04630311365428886, 0, 5500, 11, 6, 20, 0]
  - [56, 0.8976594302798769, 0.013630232339732085, 0.1001887019176719, 0, 5626, 6, 6, 20, 0]
  - [57, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5700, 12, 6, 20, 0]
  - [58, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5800, 3, 6, 20, 0]
  - [59, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5900, 4, 6, 20, 0]
  - [60, 0.8976594302798769, 0.008976600488045768, 0.0893159849712569, 0, 6000, 5, 6, 20, 0]
  - [61, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 6100, 1, 6, 20, 0]
  - [62, 0.8976594302798769, 0.008976594319992572, 0.0893159855911481, 0, 6200, 7, 6, 20, 0]
  - [63, 0.8976594302798769, 0.008977045328599227, 0.08931594036555476, 0, 6300, 7, 6, 20, 0]
  - [64, 0.8976594302798769, 0.01169118062358718, 0.0930491198917632, 0, 6400, 5, 6, 20, 0]
  - [65, 0.8976594302798769, 0.008977061110931477, 0.08931593879725175, 0, 6500, 5, 6, 20, 0]
  - [66, 0.8976594302798769, 0.008976594311269947, 0.08931598559202507, 0, 6600, 6, 6, 20, 0]
  - [67, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 6700, 10, 6, 20, 0]
  - [68, 0.8976594302798769, 0.008976594302798777, 0.08931598559287637, 0, 6800, 10, 6, 20, 0]
  - [69, 0.8976594302798769, 0.011337672681000738, 0.09212410551361519, 0, 6900, 10, 6, 20, 0]
  - [70, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7000, 10, 6, 20, 0]
  - [71, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7100, 7, 6, 20, 0]
  - [72, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7200, 5, 6, 20, 0]
  - [73, 1.0124278957322732, 0.0191008732601215, 0.13395216910887822, 0, 7366, 4, 6, 20, 0]
  - [74, 1.0124278957322732, 0.010124278957322732, 0.10073530372299076, 0, 7400, 6, 6, 20, 0]
  - [75, 1.0124278957322732, 0.016938280850230823, 0.12085635797115057, 0, 7500, 7, 6, 20, 0]
  - [76, 1.0124278957322732, 0.010124509667446017, 0.10073528056169138, 0, 7600, 1, 6, 20.01, 0.01]
  - [77, 1.0124278957322732, 0.010124340485531166, 0.1007352975410328, 0, 7700, 2, 6, 20, 0]
  - [78, 1.0124278957322732, 0.020308575833518326, 0.14173258920872914, 0, 7800, 2, 6, 20, 0]
  - [79, 1.2431400265985688, 0.03267995818063115, 0.18677846897264314, 0, 7962, 3, 6, 20, 0]
  - [80, 1.2431400265985688, 0.020959342574009887, 0.14928917313939877, 0, 8000, 3, 6, 20, 0]
  - [81, 1.2431400265985688, 0.015145986586774686, 0.12633870442952025, 0, 8100, 5, 6, 20, 0]
  - [82, 1.2431400265985688, 0.01243142157325112, 0.12369086876171775, 0, 8200, 9, 6, 20, 0]
  - [83, 1.2431400265985688, 0.012497024554104098, 0.12368599876028095, 0, 8300, 2, 6, 20, 0]
  - [84, 1.2431400265985688, 0.012431400265985847, 0.12369087090299619, 0, 8400, 8, 6, 20, 0]
  - [85, 2.127491702562216, 0.03370631729160792, 0.2440902801765425, 0, 8516, 5, 6, 20, 0]
  - [86, 2.127491702562216, 0.027960961107245486, 0.22122782280172285, 0, 8600, 9, 6, 20, 0]
  - [87, 2.127491702562216, 0.02795425155917955, 0.2212286605428719, 0, 8700, 7, 6, 20, 0]
  - [88, 2.127491702562216, 0.022733226160538675, 0.2120331366024272, 0, 8800, 6, 6, 20, 0]
  - [89, 2.127491702562216, 0.021274920860482736, 0.21168275127438327, 0, 8900, 9, 6, 20, 0]
  - [90, 2.127491702562216, 0.04037442075260809, 0.2830392549715284, 0, 9000, 4, 6, 20, 0]
  - [91, 2.127491702562216, 0.034677354949512684, 0.24904261628679586, 0, 9100, 7, 6, 20, 0]
  - [92, 2.127491702562216, 0.04199517296427677, 0.2584776735702169, 0, 9200, 5, 6, 20, 0]
  - [93, 2.127491702562216, 0.03467735494883462, 0.24904261628689192, 0, 9300, 4, 6, 20, 0]
  - [94, 2.127491702562216, 0.03473771433102804, 0.24903492747613065, 0, 9400, 6, 6, 20, 0]
  - [95, 2.127491702562216, 0.021274917076223202, 0.21168275165471218, 0, 9500, 8, 6, 20, 0]
  - [96, 2.127491702562216, 0.0212802602240582, 0.2116822213235786, 0, 9600, 8, 6, 20, 0]
  - [97, 2.127491702562216, 0.040965302444567156, 0.28697592448663317, 0, 9700, 8, 6, 20, 0]
  - [98, 2.127491702562216, 0.044181814363974024, 0.2878244224966428, 0, 9800, 4, 6, 20, 0]
  - [99, 2.127491702562216, 0.031678258376468656, 0.2346947970996629, 0, 9900, 3, 6, 20.02, 0.02]
# checksum fnv1a64 38ece9d1340d3209
