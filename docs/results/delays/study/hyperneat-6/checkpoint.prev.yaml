taugait_checkpoint: 1
generation: 99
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

rng: 13693173473968395825 18272429434749774106 5832434179306367524 9322416241577106098 14212868700970462682 6666814238752861968 1732829124600455054 15060751126297438281 1761760553044222091 13855159338617793631 5256577464205725942 4553629614217792633 1837589791662028437 2954415411637691350 6501038161256445130 17208003015629548485 11373464110327152440 15235091734352404931 1397278574884167776 14978424823008916197 6376803122162591480 9010211553398560273 797581919197740916 8377117222072437015 17159976538026920323 869686730213422349 4246116085731774335 11791210597617717982 13320760708171393327 82671155341437441 623768119637381784 14204216512024722011 16781793942402690185 3188697991730667343 2139701841379860892 5619413915638191186 11948833639704905047 2210250911512480887 10499818216497282912 2387026171196662100 6503282841324808285 16039454409868787081 4760451572739833568 7490693583109786934 2570504423782846511 17218153423459247986 5283014191242970177 130790122005825151 4437181473176206305 3745509497095339216 916722734456103533 10585936724647446208 3765276988192845177 7125556626415585934 6546752450213612032 11209395383679645256 2404604121951393366 3834466206444866520 17861388578975207805 16933384435553318472 761805321603518927 18393205829010140289 13024878391908232355 8188711363457635549 9652538824035055718 11150854816181148396 17409039413797236490 5152242303351715379 17152212280974232016 8532208934376808812 9873461964908514820 2100705593835771652 5669105487824789451 16316031318350171890 4429087169389205993 7637898544221771050 4066717176325038564 12493769544773094871 9274484013013979943 13358749943143842934 1207546446212125433 17554944019398804184 6167984186710347103 685019399117312909 5140054844164074914 17016272195704621314 12027532094052200758 12875909376321379406 11031254373069277738 3248998008449572639 10199474887668806388 15669457620167601100 16828184441766945559 11183180388847852847 1088435355078540996 111077510768144070 1723665598023859272 11967612997164963786 7511394932137324785 9102146976286614828 8320037253702916245 1677189574060163309 3552319821035760411 4799317748846418948 10655938982595193040 7556418648279879537 12499494978018294903 16256291585602207098 17932115360254525818 3526841694201473331 12527512076698727820 16434348932578784336 4365416457824431084 7884996705046699319 12679781221581150275 1035173005458256611 1841056075433291865 527384080409909950 638292842586668664 5513845283000811104 783733298880116214 7145508452504714248 8600203012632450881 122620565685563600 9655538325560267157 8506374137468124033 14313658838734204861 5035687119478654670 4369827906810229021 10916949648680656391 537110644823247914 13515299454319765333 16560881626677445937 11128798257477507802 6631748752182126412 4509437978532510917 3552221617980418436 3232447261349866573 5387154414491860478 5231036719961530130 11952853924926946949 1275197360520914112 10121080451378349645 693362556279078596 16667853598363640781 1528059258319482941 5574433244695696281 9514364524406086173 2375086105232273096 16770312528221297129 4484715596626156868 17707993584988324897 1491858610458894617 9931361964766532439 497550775368385784 9965772283297285630 14046140901071987885 10579216123862416772 11471590335241278159 9268146629183276661 17486239115599552341 787765042818148201 16155177063721843981 8426531449960685066 13085106834828649077 10444426220646297629 10179249238694047160 15609295324105929825 8875816614682104517 16325916937471570998 9648309029206491799 13786959616980703071 1841138259166003181 2339921228528493768 17775579251675646301 3475884017948133711 6692145813094056444 1343483058978609065 6984336127126532259 10794209586611091304 3481173757724671616 17037560939218901270 15132219537833701768 6428384968608594180 5515287246202286979 9630782193412218186 12971692418663606442 15151955994307640886 7061483044457719169 2418336335576137436 1522242141001970437 15474926077773183086 10228917553765928724 16545444182598183693 3115890581581575504 13511708251948500423 6996783270014684789 3012923500813940310 10112133355233741847 11037980009069392680 3676473371165539420 8655357269767638113 798758771718905578 15676014066206396024 6150328762903352216 9231521117483746217 5899256246335645303 9439895939806368406 1072249328314514599 17656227991449643580 5444669896355041766 16898867116796382203 12075079124424137013 7450051233932862962 13384269394133726218 9233617655033886476 1846959124288614087 11673942797655492326 16053395708145002980 2066413912127311537 8797990534528682483 4922874573536367613 5058239257349693855 4436098840508263217 18370565671786250585 15791354522053025724 7371709130396898148 16528606856765714013 13631172172548539047 1364051336460431999 2724202330696209667 8998204180788037501 16377685348324812343 5807655484032800556 6201933154448791313 6351860433433158368 17382535819514742369 1265657284346129918 6967368557414483009 897559875682013018 4382984336597521234 6110314417611202252 16796094638908387364 35393671697274581 9809879929741254602 11960832835254952112 5327165521859237391 1071695980256985789 4635285091968135795 5190668912575202545 12908658780496405474 17852314356641048250 7609780304823124567 15106569399002695541 6220696959705756366 10264693930745806459 5856329155515891667 15306923636358185538 9486919923429634257 7082647179547961825 909421969471008334 6900452102521974197 9720885875487884904 15928302019208577836 15838746903838982518 11281291920245028758 16560446527650301874 17818898965257543156 18353695592824507434 2116021479688055171 2985827562304954926 13480778485298704142 8403212513712843382 6963023018960634440 1707488968440478452 17484648058519874026 13218755376301351038 6948472430062888281 4329475284773991064 16100743066237769863 7968155372670029023 12832844805320803985 6709397539250242348 10728941178748731119 3420415864485124230 9048409953547430540 16628486862913717872 215039474750477684 17668310358235897269 6565050130867279880 17289697650557988579 11504339790643051441 13475747917780913569 9578666533286144382 1047288162961774853 16277986858375384809 14595638404259572063 18286225963812068840 11766300197117856101 7095563917480215793 6497361337436357510 8412333045618938722 1673538724844943609 8281756160235484875 13333111050875266513 16181154449916946494 6130776353376276271 12998844554715936874 270289991623283705 4674644551941230342 2362081191625005186 5616622197354288911 214
next_genome_id: 10000
next_species_id: 33
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 6, 10], [1, 6, 8], [2, 5, 7], [2, 6, 9], [3, 5, 12], [4, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8703307529529017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3042360510778974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10365871553424416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61535894475572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.022674522180630485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8816594384579225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9154449206648984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6109354483778918, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6603031516333833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46045395224445473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0375971475177177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32240507197852136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.570607021137717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15748618633999517, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15870047929583153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49983899410260496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29480578090172016, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.810212767961953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0297424671988833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.433099947679562, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5238954097768136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.105659836192699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1217635830935238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6491128748863062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070224199511103, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6287960275188813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8501807094779354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3800434506687926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15340068575505195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1733995445687668, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6115323863060872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33617473209229953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8501807094779354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.882567758789218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0234654839509973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43777897767416507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0275629020931971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9109010866831926, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5442635992899975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07364755293848485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7488404506016229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23489202711960844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27097636213570075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3624541587606704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29929286695045926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1585873967878435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.662822558149789, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.438123636014207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22272781921498624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2558992412096637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2942778978478884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2247077972079405, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8006405328528824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0234654839509973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.609299816505069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9109010866831926, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5312637800624005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5858107741207134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46045395224445473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0375971475177177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9487705865780178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37230287414072033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9263701263058273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7072073485799861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38342551884307696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4747044043749509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.075003135198777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7643594287008277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321570126276878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.987745682392031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9774578749629956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5539495837146626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11717218832907869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21906794990214823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2290997738209148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6231754938307277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37809286964282773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3388936731190701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6577051566534722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8821010929984695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1269589528698847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.022719341917644242, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14796163349436386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7152231393341577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5321440792847705, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.293853952272049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1601424967595707, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43777897767416507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43944420929621797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2043450986689066, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6648095825104442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1691358087730499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09025942006070364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.283116235740353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8803314519298095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.045971797112160984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.823192347639343, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43390372473410166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5851814571102746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5717060888370538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3365487279502928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1751399831656484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23463830161414967, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.035154883154044025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.105659836192699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29480578090172016, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6603031516333833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.035154883154044025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07930937049487619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29480578090172016, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.810212767961953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7488404506016229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39747051367950215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43944420929621797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41663642001231793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3565958253633481, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5442635992899975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9154449206648984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9719468640499391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051777905595970536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8655334840707487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.928077317495035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6181980718643323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6851035288734161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.361555776928091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3081479800956877, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5928753874649431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3636296831655745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2733775655530477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7033128554860255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1220182898084448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9719468640499391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051777905595970536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8655334840707487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6895293708917589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.613956152646902, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6851035288734161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7323226878602042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3081479800956877, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7202132388282352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08202668894902407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33910327621834474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.160193638842806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8151504884986358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24438718042977903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19155762037917734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5835183626629645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06284340600443472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8442871914628548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06547581348182864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -1.7345989736667273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25009351705990124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1601424967595707, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7847481110156687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.283116235740353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45984129171232674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.045971797112160984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.18349993465028036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15986422189722382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5851814571102746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.042849415792421075, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3691775820741339, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15015673205507463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051777905595970536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2583734553281263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4694083573663381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070224199511103, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33617473209229953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43291395218096523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5928753874649431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0234654839509973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5118940178168796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0275629020931971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.045971797112160984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6054706412475814, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34387653022019793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07364755293848485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37809286964282773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8821010929984695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0682873574864498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8286465929306078, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1522065253895859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.438123636014207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6507058929237453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4702828344244625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.594650825272576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4140110032896242, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09025942006070364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4747044043749509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.609299816505069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0275629020931971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5042459881602275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9109010866831926, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.17223164105020727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9663403353179253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07364755293848485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9441656034232696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05556485894605185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1450637779875508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2733775655530477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2737788197155433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.594650825272576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5661814651295851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5114522885780801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06547581348182864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8134304807292925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7345989736667273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0799001489523668, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37809286964282773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32718729094231047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15340068575505195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13106196732721978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2579249058718218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01886729961597733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8821010929984695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6635525493213915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.387960731373179, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6603031516333833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10224846653215236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.370935023906779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.034345282663751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7993413211631888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5431351780858542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0629091879894421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.035154883154044025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49983899410260496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29480578090172016, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9774578749629956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8057147917787048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5539495837146626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.084178698304699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6851035288734161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.361555776928091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3081479800956877, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28156149832704824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3800434506687926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5409219873435229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3217014563494644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.183192369770032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2848712323043068, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.08416941986241816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33617473209229953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.706201182490375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37684319183077314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10224846653215236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7387439303706063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32240507197852136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5531617690148902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1510913200982824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1577802972415043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49983899410260496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29480578090172016, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46045395224445473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2786239553399312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.459807967918476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0457980821773638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4140110032896242, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09025942006070364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4747044043749509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23608484685776437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43944420929621797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.433099947679562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321570126276878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8957082795616091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8006405328528824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3333793641094056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.438123636014207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6507058929237453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9663403353179253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.594650825272576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4140110032896242, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37809286964282773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06284340600443472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.03683068192343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6115323863060872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.682582646073814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.387960731373179, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33550609315549274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0339838687380287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39747051367950215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3809615729678488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8942540692411919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070224199511103, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33617473209229953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3380791738717535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9065824171728947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32291227164273273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2733775655530477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8868716812051531, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23953704859608993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5875850241910936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1315203884161052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15955983068393464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8655334840707487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2673179390975722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6032675356167672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6851035288734161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.706201182490375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3081479800956877, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3800434506687926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6072593675633701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2583734553281263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.045971797112160984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9109010866831926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17223164105020727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33617473209229953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07364755293848485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3686533300683048, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6720829190620684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06284340600443472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06547581348182864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5276425124315616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7284993896205645, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.08416941986241816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1305282986461032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8501807094779354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1601424967595707, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7165976746887487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.438123636014207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6507058929237453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4140110032896242, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28156149832704824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6965039775888957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8655334840707487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.928077317495035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01102847622165587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.565819928567501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1095914634894908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3081479800956877, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4397562438286071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8134304807292925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8239779930001804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6800389236575086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23443950874109165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6709074665382889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5550176104978101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.183192369770032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24438718042977903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3456031814343818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9765492651118794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28156149832704824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08202668894902407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051777905595970536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5539495837146626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.183192369770032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2848712323043068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24438718042977903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3456031814343818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.361555776928091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.810212767961953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0605296341840766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20741736381190334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.433099947679562, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9150818801118041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.662822558149789, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0308202148949608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3636296831655745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.938725183374901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070224199511103, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.18360169127178688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5930758143352453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8006405328528824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06284340600443472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03623854137762661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06547581348182864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8134304807292925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17223164105020727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9007006533674897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1601424967595707, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4567259423023818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08198371072845312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05556485894605185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11360298335975794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7983582614679867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9733695881805053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9154449206648984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023349366189489018, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8231579704386334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5512269404594103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1111468610944524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11717218832907869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0761172950613465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6231754938307277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6603031516333833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5581689469446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7387439303706063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46613083077770573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5531617690148902, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.1319269201388263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.035154883154044025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6231754938307277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29480578090172016, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19254374370861316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32718729094231047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15340068575505195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8134304807292925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.444092505375963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6115323863060872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7031453505161722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.387960731373179, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9774578749629956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051777905595970536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.044304100018489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0660487277794242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0499342247206829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3456031814343818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7072073485799861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1058566851779309, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9774578749629956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24812801348709496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5539495837146626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9847100672088724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.433099947679562, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.09248137928658251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3456031814343818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.361555776928091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.387960731373179, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37809286964282773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32718729094231047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15340068575505195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.031012500343890748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6233398852549836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2132758404406925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6115323863060872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1862822719176798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9366075288924554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.387960731373179, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4021199819552656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051777905595970536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8765651286917827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.928077317495035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9959520885186748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8943160631363767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3081479800956877, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.810212767961953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7079788944449247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8236169211634077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06547581348182864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7345989736667273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5442635992899975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.105659836192699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0549574684980905, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37809286964282773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3636296831655745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21702822796824223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26533876303223203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.522799081531766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7088580650500531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8492070945278946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9366075288924554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9719468640499391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7488404506016229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39747051367950215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8765651286917827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.928077317495035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8124754143376713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.361555776928091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6767994485392905, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7610052774027187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.438123636014207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6507058929237453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36612572499338664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.594650825272576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4140110032896242, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.004976387406757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2786239553399312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.459807967918476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9102723394378538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.662822558149789, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.492276804880199, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3800434506687926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22455611174113624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2583734553281263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9847100672088724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.4505477166206062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4417505869778613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.564225643630637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.296953606706643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0234654839509973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5118940178168796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33291612643262075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6054706412475814, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7678186237108956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2810090937646805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3687281823128844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8006405328528824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.522057693834723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.609299816505069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21256221570067757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61535894475572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9109010866831926, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9154449206648984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.662822558149789, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8006405328528824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.571374911593615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9654458196568614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2786239553399312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.045971797112160984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9102723394378538, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.17223164105020727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9663403353179253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9669586473815075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2123686948960457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7229773659213515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5679306464388383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8765651286917827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2917384204871116, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.299012762528272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3782510324867485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0211977827245446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.295752945187627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.216318673180971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.045139160995476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8897370130846906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.361555776928091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6111805038462699, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28156149832704824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08202668894902407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33910327621834474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.183192369770032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2848712323043068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5572207231903301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7534119541172495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.706201182490375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9089080467498418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43944420929621797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.105659836192699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11663628635178142, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8703307529529017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051777905595970536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8655334840707487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.928077317495035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4941383309003398, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.18349993465028036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7845218971950495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9236346438548257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6286954515403516, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09025942006070364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5321440792847705, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.632250408468501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5442635992899975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5526156517100413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6603031516333833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.982410029378947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05556485894605185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11360298335975794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9879711707080069, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.035154883154044025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9154449206648984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.034292893255359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4193550241276842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2786239553399312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2043450986689066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5471371513889165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5581689469446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4278942376361956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0761172950613465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.65012526092115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5187223674668743, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8574690996168959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8416550217972014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28156149832704824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32718729094231047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33910327621834474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2729080035604237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5613513472579498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8821010929984695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.706201182490375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9876042196450339, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3030885797339828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4490699397097544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8134304807292925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2733775655530477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6735787906944355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2865445276898135, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5581689469446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0761172950613465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.670136209964369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5934841208653192, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.340359170387289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46045395224445473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.051777905595970536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4298002296833934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2596897818389836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.368885904578909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.030050169689450575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5980957760030676, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2851106911038408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43777897767416507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2583734553281263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5456887616523354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.88497686609737, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.08416941986241816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5442635992899975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3340785031644624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.266303705908268, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.027110290151897587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9515654325276142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.438123636014207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6507058929237453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9101722529976066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1601424967595707, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7488404506016229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05556485894605185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11360298335975794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6454061701296929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11839955036751885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.154330007291995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4100942414179283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.793296027396676, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3702295457556921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5581689469446045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8765651286917827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11717218832907869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0761172950613465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1559143320646414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6231754938307277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.549234565027236, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7488404506016229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5923482450313842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61535894475572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39206568665618313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8034314880463673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7951114074002116, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9719468640499391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19941405786403554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4800851429784396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1521075131889077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5353831920686274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48023059906849963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6851035288734161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9366075288924554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.387960731373179, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8753725850582148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20882467352177345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03165424962837726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.576209109308053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41537648241323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5321440792847705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21099518995789826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5442635992899975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7462802375677452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3524621862131614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6507058929237453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.790693502802521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.594650825272576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4140110032896242, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.548438388497356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3148255317877773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763027820357949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11360298335975794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7387300606506862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6735787906944355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6231754938307277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7004890535620825, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8703307529529017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.283116235740353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35886309218126117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10365871553424416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.045971797112160984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.4624034493826036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8816594384579225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5851814571102746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.151258485293035, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8248933451252425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43862144461713104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6940923913113142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10365871553424416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.045971797112160984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7500295832872814, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.48781851315076796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4194174111954405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.361555776928091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.392055487916678, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9149601747849404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4278942376361956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8260605626810505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8510327446485619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5726389229273592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5469618886753431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2609167759535305, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06284340600443472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43777897767416507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06547581348182864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.727531129013234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1538451092180195, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -1.7345989736667273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6779248395534764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1601424967595707, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4512313592613617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06284340600443472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1939324369888079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.422667294222279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7345989736667273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.023618882945809, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8308189491761567, enabled: true}
species:
  - id: 0
    best_fitness: 0.1646096561288131
    last_improved: 84
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9840
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8006405328528824, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.03373822204191915, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.0759823673274812, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5491867945818902, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: false}
        - {innovation: 6, source: 1, target: 6, weight: -0.35046736220321684, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9898865195552178, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3558241934224782, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
champion:
  fitness: 0.1646096561288131
  generation: 84
  genome:
    id: 8419
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
history:
  - [0, 0, 0, 0, 0, 0, 1, 6, 10, 0]
  - [1, 5.695707769244751e-58, 5.695707769244751e-60, 5.667157675829111e-59, 0, 135, 1, 6, 10, 0]
  - [2, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.129288377512456e-17, 0, 235, 1, 6, 10, 0]
  - [3, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 300, 1, 6, 10, 0]
  - [4, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 400, 1, 6, 10, 0]
  - [5, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 500, 1, 6, 10, 0]
  - [6, 4.1500909695103754e-16, 4.150090981314539e-18, 4.129288377393826e-17, 0, 600, 1, 6, 10, 0]
  - [7, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 700, 1, 6, 10, 0]
  - [8, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 800, 2, 6, 10, 0]
  - [9, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 900, 2, 6, 10, 0]
  - [10, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1000, 2, 6, 10, 0]
  - [11, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1100, 2, 6, 10, 0]
  - [12, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1200, 1, 6, 10, 0]
  - [13, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1300, 2, 6, 10.01, 0.01]
  - [14, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1400, 1, 6, 10, 0]
  - [15, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1500, 2, 6, 10, 0]
  - [16, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1600, 2, 6, 10, 0]
  - [17, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1700, 2, 6, 10.01, 0.01]
  - [18, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1800, 2, 6, 10.01, 0.01]
  - [19, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 1900, 2, 6, 10, 0]
  - [20, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2000, 2, 6, 10, 0]
  - [21, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2100, 3, 6, 10, 0]
  - [22, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2200, 2, 6, 10, 0]
  - [23, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2300, 1, 6, 10, 0]
  - [24, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2400, 1, 6, 10, 0]
  - [25, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2500, 3, 6, 10, 0]
  - [26, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2600, 1, 6, 10, 0]
  - [27, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2700, 1, 6, 10.01, 0.01]
  - [28, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 2800, 2, 6, 10.04, 0.08]
  - [29, 3.5872657664071024e-13, 3.5914158573766125e-15, 3.5692450495146986e-14, 0, 2901, 3, 6, 9.53, 0.05]
  - [30, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3000, 2, 6, 10, 0.03]
  - [31, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3100, 3, 6, 10.02, 0.05]
  - [32, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3200, 2, 6, 9.98, 0.07]
  - [33, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3300, 4, 6, 9.97, 0.13]
  - [34, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3400, 3, 6, 9.4, 0.11]
  - [35, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3500, 2, 6, 9.51, 0.07]
  - [36, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3600, 2, 6, 9.42, 0]
  - [37, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3700, 3, 6, 9.24, 0]
  - [38, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3800, 2, 6, 9.54, 0]
  - [39, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 3900, 1, 6, 9.37, 0]
  - [40, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4000, 1, 6, 9.54, 0]
  - [41, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4100, 1, 6, 9.54, 0]
  - [42, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4200, 2, 6, 9.59, 0]
  - [43, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4300, 1, 6, 9.74, 0]
  - [44, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4400, 2, 6, 9.3, 0]
  - [45, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4500, 3, 6, 9.16, 0]
  - [46, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4600, 2, 6, 9.13, 0]
  - [47, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4700, 4, 6, 9.19, 0]
  - [48, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4800, 2, 6, 9.23, 0]
  - [49, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 4900, 3, 6, 9.69, 0]
  - [50, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5000, 2, 6, 9.28, 0]
  - [51, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5100, 3, 6, 9.53, 0]
  - [52, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5200, 3, 6, 9.5, 0]
  - [53, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5300, 3, 6, 9.72, 0]
  - [54, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5400, 2, 6, 9.52, 0.01]
  - [55, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5500, 1, 6, 9.38, 0]
  - [56, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5600, 1, 6, 9.33, 0]
  - [57, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5700, 1, 6, 9.45, 0]
  - [58, 3.5872657664071024e-13, 7.174531532814205e-15, 5.022172072969941e-14, 0, 5800, 1, 6, 9.39, 0]
  - [59, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 5900, 1, 6, 9.24, 0]
  - [60, 3.5872657664071024e-13, 3.587265766407103e-15, 3.5692843711377065e-14, 0, 6000, 2, 6, 9.44, 0]
  - [61, 3.5872657664071024e-13, 3.587265766407229e-15, 3.569284371137704e-14, 0, 6100, 1, 6, 9.22, 0]
  - [62, 8.048555874546302e-10, 8.052143140312709e-12, 8.008176723989573e-11, 0, 6222, 1, 6, 9.26, 0]
  - [63, 8.048555874546302e-10, 8.048555874546301e-12, 8.008211982024253e-11, 0, 6300, 1, 6, 9.31, 0.01]
  - [64, 8.048555874546302e-10, 8.048555874546301e-12, 8.008211982024253e-11, 0, 6400, 2, 6, 9.34, 0.01]
  - [65, 8.048555874546302e-10, 8.048555874546301e-12, 8.008211982024253e-11, 0, 6500, 2, 6, 9.37, 0]
  - [66, 1.966908803005637e-09, 2.771764390460267e-11, 2.10705860802109e-10, 0, 6670, 2, 6, 9.57, 0]
  - [67, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 6700, 1, 6, 9.59, 0]
  - [68, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 6800, 1, 6, 9.7, 0]
  - [69, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 6900, 1, 6, 9.66, 0]
  - [70, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7000, 1, 6, 9.39, 0]
  - [71, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7100, 1, 6, 9.35, 0]
  - [72, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7200, 1, 6, 9.33, 0]
  - [73, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7300, 1, 6, 9.35, 0]
  - [74, 1.966908803005637e-09, 1.9669088030481727e-11, 1.957049548924602e-10, 0, 7400, 1, 6, 9.26, 0]
  - [75, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7500, 2, 6, 9.26, 0]
  - [76, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7600, 2, 6, 9.38, 0]
  - [77, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7700, 2, 6, 9.27, 0]
  - [78, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7800, 1, 6, 9.27, 0]
  - [79, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 7900, 2, 6, 9.4, 0]
  - [80, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 8000, 3, 6, 9.3, 0]
  - [81, 1.966908803005637e-09, 1.966976514317894e-11, 1.9570488695602604e-10, 0, 8100, 1, 6, 9.49, 0]
  - [82, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 8200, 1, 6, 9.54, 0]
  - [83, 1.966908803005637e-09, 1.9669088030056372e-11, 1.957049548925024e-10, 0, 8300, 1, 6, 9.57, 0]
  - [84, 0.1646096561288131, 0.0016460965809572189, 0.01637845398548412, 0, 8419, 1, 6, 9.43, 0.01]
  - [85, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 8500, 1, 6, 9.35, 0]
  - [86, 0.1646096561288131, 0.004075510312670867, 0.02422138673854178, 0, 8600, 1, 6, 9.52, 0]
  - [87, 0.1646096561288131, 0.0016460965730895837, 0.016378453986274903, 0, 8700, 1, 6, 9.73, 0]
  - [88, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 8800, 1, 6, 9.64, 0]
  - [89, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 8900, 1, 6, 9.6, 0]
  - [90, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9000, 1, 6, 9.44, 0]
  - [91, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9100, 2, 6, 9.5, 0]
  - [92, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9200, 1, 6, 9.55, 0]
  - [93, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9300, 1, 6, 9.56, 0]
  - [94, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9400, 1, 6, 9.69, 0]
  - [95, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9500, 1, 6, 9.72, 0]
  - [96, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9600, 2, 6, 9.56, 0]
  - [97, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9700, 1, 6, 9.65, 0]
  - [98, 0.1646096561288131, 0.0016460965612881309, 0.016378453987460944, 0, 9800, 1, 6, 9.73, 0.01]
# checksum fnv1a64 388b025f35e34f02
