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

rng: 3195292658517719963 5485438686923933765 2113649171456910381 2930868214782501934 1609141835530959787 14657957220142112089 14532242216990951111 14089502940860949779 2848088308248063096 16952202617422932495 12493495668810289901 5004540615760577809 4188442721220941902 13399937289626508150 8948392365707840528 4711597274039770603 1417893440728779716 13746009418303212134 6864906503049692017 9224343407170941721 11030521254532390302 8630192255540774196 2995706613130928901 18335061686559140116 9454928568861547385 14666367502955949210 2461645193350713272 3823138024726574694 12975514147592257171 7030888320189500509 11646133499865985090 18323555026688550580 6702727209537479678 2225965573077041854 13546992087216148922 8749384843090080873 4087203194907935854 17769910025958403723 8205413547584973281 13707656565103889703 14527322183756609373 3569354190779107998 12880503597030968691 2139762732899333935 16138076521025919783 4673619064077873781 10760067908099897298 7169697964196144215 16478416582223574458 14359459461026184198 17524902171242053877 6433150855000746563 16092249064672513257 12286657526878558508 11796596357299050245 6445054364341004256 16949666788747972484 15379780327665703350 3589642139101938584 12676977089143604967 9427548082412394481 9202357131694646922 11714553868234284171 13765745737018710422 10646178694741008927 17701767957019587612 17669509936483728794 674830888827298725 14533675235479759451 15617182129481279940 14495471276895884786 11664311061082760261 12347845078695891815 1521401801808158536 15811567134611720759 12020351848043544758 16402874044534923234 11473833408035911937 6799879850278479650 7515976543267127162 17161579480261249439 12496492622255406358 2061631978925459964 2083300870904576321 7234260202275816484 8801736133516253622 8942269186219644905 5132857608418572279 15222761046587525704 15891492640606822704 15253375274059503274 17468449408580906108 8431614748179764686 2056811214725078273 8410797302011144409 14915038660826939541 7103914807617114451 2159241988975842737 12474337068899440125 12970656938132491981 14354434665187591976 4579690248701491363 16216202393172836434 17626401753580423830 774820035608833453 694390785025444180 17509399145799374816 12147079659693247718 1509299273811434540 8823140310901278921 10889003713291492273 16564745573041002274 2547869849566899044 10771734666442179473 4426862655319712407 6538988909506202384 14603546296554200716 4698395468391747661 7845005178497087683 13154109050111638449 8024681572212123052 11605589464792270455 17273230155532902424 385510260066729119 14844474430767884640 3991619967524447383 791820645647823100 16872021288189893259 7819110430768016707 5731550258006790342 5721128866267294507 3423522168611042680 8137606786621823876 7341972371871313500 15250904422458591731 17263030438301531982 6508745850867207657 12905959162365347669 16828153796949967089 8665466876173070320 8753169306787742604 3409500567943450001 14817669146900661920 16774664584499570161 1587347557336873741 7256759290040639905 11671125082035362889 11192296515359677352 15764423252743438193 11756132144344562075 5992350656560324457 10569605667800599380 12756129704044655005 9268650769905637905 9130765403303882187 1804539716244526713 14510720973748310728 6306895626939022433 17582313878637129807 5331710858705951166 1040100687976833722 9174147740868915013 7693674483730833124 2040357221940533003 3834732858469223431 7885559405075221269 10442644699026153958 9553633140279444771 12515856727181364478 57004109081540547 18362148934132715383 5309682548877563437 1963261278052826442 16286215185269445836 16018941317625640489 3474739817607396191 17420133177841788968 7765371170631321504 10295361255899229804 6965900059736419752 3808855479086554801 4314616492097028173 5275419646509844460 12612517057870198298 17976013818399409594 13459616407279343010 5092899635057518895 15581572195239329899 17252674519076098521 17760901724102625744 17892809932910261657 336039525309206680 16697848634936543745 8601056307082068555 9223590085367836600 14246178995261774207 3107723293618746646 2167276227325289521 14489226372366558692 9842467589142256603 14077528835891061232 119013697773913863 9197058050003498067 6854027717363563128 5480941308379421628 12611119677575466500 4695119126551461594 5047792020590581162 4282890144456888075 15107050717935894819 3029039462234470646 11302532801529576332 9649475661989082293 3912782690223993162 14875755881151643788 8450191786899630506 3467568488811912403 17730791458249447664 942094911869930012 17004486237921649128 1172366970506158631 12545169074295390001 15400500594916391095 16408611122280819874 10970980130010528914 11339493194094918507 16484899230461666477 11527035468175650763 17978268245358715534 3810057341257755874 13028329350711305915 6031460597088950553 3646423530375424830 13711025328447104097 16443673851347029773 11470005547459280225 12229335283219474882 2201030858864563958 7183219683987663431 11168315983626673258 10612587045191695457 7293478118657560622 8907375235179259630 5385584001917518896 11321546692946884514 7263708839738057067 15567540909551359737 5503559058891084057 5309764741717672208 12206604870452778608 869836642319542351 18120780462487678073 14088275223592846274 118438551889206896 15860021878047107323 18377189617682453995 3164099516878414965 1268045456746729909 8229233758761367610 4211699700768853774 15974166191208905202 13458037393916917550 9048347737286183547 11661408238864891214 558999363469864718 13798746257050627007 2694333218515673189 2267843846019625976 15038690130527683645 12271983763385673393 4505582143218374638 14260217288588554462 16657224987442272042 4614762768133674775 5823039767596732542 4345204016747627354 1801838109549788193 17588258058265300713 7520464717449226332 4915535635220387329 15855389781180176941 3090239707706301366 13568252708142795970 18357366542160630023 13647442049803977058 17824520152524988911 3374507152725697094 14439431604872484083 11972181506135418848 16416849962784101990 18294143166847475621 13840062980377504505 3761665657865589178 1296285504362091974 2817103045790532938 2596461900813111048 9561186352735272075 11558886224676636279 1898661867978740227 774358781010927796 10765925515678203147 3025710072500518937 1195492992041252696 7842592994045736109 1661681695911422790 13642367571694023621 18234827447800277643 11889296647470159111 827881064809075814 7252560068806221323 3482837611895707659 16001948576974279261 130
next_genome_id: 10100
next_species_id: 130
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 14, 30], [0, 16, 34], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 15, 32], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 11, 24], [9, 6, 21], [10, 6, 23], [11, 8, 25], [12, 5, 27], [13, 5, 29], [14, 5, 31], [15, 6, 33], [16, 8, 35]]
  splits: [[0, 5, 14], [0, 8, 16], [1, 5, 13], [1, 6, 10], [3, 5, 12], [3, 6, 15], [4, 6, 9], [4, 8, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.450030114239962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807215135982404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5176798263521056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4719247689439023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8825072674663352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8516343432378102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0814341296282384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.534018106426411, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2681203578061755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24675601203841468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8846994516461038, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5221070400038434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6452282486748546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.49730852269135306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9467822039172958, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28401848746935576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40514006319502993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6757787216503232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26709886493239754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4967339463072857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13710481450566553, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0151746030425044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9842302461375667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5176798263521056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2957002274386579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.735672955314755, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0525404179772018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8160492682352212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.490609155233429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7516545733853017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06569107868144677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17686536708204098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.018580988749456906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5176798263521056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2957002274386579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7037316587226417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807215135982404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0619091801746734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6556475900077733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.131267817686606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9812991590094583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0539105332776493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7196043161132235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1187732396464893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7658640821791836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9842302461375667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2957002274386579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.450030114239962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2872278218785898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0090958848014622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8911268607596736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17126482749442706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8775588862543134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.81271339269166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2265246959136347, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5176798263521056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3090289304980236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.550312764894616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9694086459203333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5417074319661088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.668707778350916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.257918793239135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19171927476706163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.734877438653305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5221070400038434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9969557643456204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6491964262807821, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3018117569774117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0343154440625386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5483485285342464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2301162773205891, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.534018106426411, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08883614737788662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.824905298347715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4215581989608768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1466150966456405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.067865301885745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5221070400038434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2627512016864462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9155360211793484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.450030114239962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807215135982404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34429492503422093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7255756826298443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4569647140259461, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.280424605146683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.312249363634839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4719247689439023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08625327950083184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9694086459203333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.534018106426411, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08883614737788662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9828507245080099, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.067865301885745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7621691892599751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.57448316803303, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5282541907325544, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011932581597384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4693117075699273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9694086459203333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8808333990557462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7384185058751047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6150617765623413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24675601203841468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1074229981202885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3965657253363407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1229459545337694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8135063444694073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9458732308096787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9969557643456204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8205203592598972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.381187474725291, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011932581597384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4560647821691326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.336563206085969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.677816112977678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.678455651634502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.059045495783950824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1074229981202885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4846747703468357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.160127553792355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3064532441395775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4574246988596036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3231105563634225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4933161297868048, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3070925268240111, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4719247689439023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31060774216128817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.781496499059432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3410749137045277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.011132802330568542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9475107109688454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4842961655214282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6743671845782218, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9703885928440672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3065167544763923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1155774100599722, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3232907324088037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.490609155233429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20008726570342483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.699861554791336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08883614737788662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24675601203841468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0654868009800025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6711054802533447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9842302461375667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4886510504328302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9155360211793484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7237072684570296, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9053418695830144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06455676737869709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.20239134629396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19336612267243553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7752882664888563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5176798263521056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7016328488256875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4719247689439023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8011315357630988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2996109147358032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1074229981202885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3064532441395775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5221070400038434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9969557643456204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27789029228753986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.872581823175189, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9467822039172958, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4719247689439023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1241462151638837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8917297256986132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25760320648109586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.600665695861539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.067865301885745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8618424864027143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.008202361619051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6827526338310728, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011932581597384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9592513048924112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6404317502829888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.336563206085969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0814163195202443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5884904204647752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47269180859040355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1588039252510567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28637753199326366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8733265560357427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3064532441395775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4194343591278593, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4078781116483186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5990627025589792, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807215135982404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.840161435358552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9272111793742444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.336563206085969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7850087111215955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45776727698794883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9869592640580827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2996109147358032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1074229981202885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9842302461375667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.904371598442887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.091829987324499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.473874879739634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.336563206085969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06352577806033097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.569337530186578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6545065830437726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3016802963615052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40572320561733133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9458732308096787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4078781116483186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.475222954275458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6292848141009293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3583784808568336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7555504132336504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.00559276807422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.020715855429897123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.658982739034309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.0173296938072385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0450305258773542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4783768824708362, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5593750599668814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.051690303613001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7229973849213627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09355413897635403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.029137030755891802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394779642290022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2785674487314607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6109440073929648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2507370207032287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8586783337139192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8350682664769336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.665692437526551, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8179977697617842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.016266501796938004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4908708680895628, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7889400865720608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3361716868705464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8479569840063579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.161837006581996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9848498411977049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.057867388027992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1046954847510442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47031629773374156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.605710438999442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6160118615909493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8699383246160952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.586091692785979, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4395627607600843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0428965514030235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09355413897635403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.060721131582619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.256321667413182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.575318135104613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8586783337139192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23962165575475702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0165520684109721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8745815837252044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5327570335925547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3424007566828403, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.381766389431267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.654865149521572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09355413897635403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.029137030755891802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0622419976690907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7242609312589545, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8350682664769336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3302394445280457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0165520684109721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6311372986146505, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3556260234855996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1488169727831113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9372527776715388, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4395627607600843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7551817008175026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0147519272731809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09355413897635403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6622415328357198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9971556383364651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.658982739034309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0803040630536591, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0450305258773542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0165520684109721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4783768824708362, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6311372986146505, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29565983950334107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10568070931345397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43125756525604264, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4395627607600843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6196380722030033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8811417984044884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09355413897635403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.029137030755891802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03941266972818597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6109440073929648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29608380733187567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8586783337139192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.830941234426255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1392051138310917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9256833505971764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0165520684109721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05726458844256643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6734162299282918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5327570335925547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7889400865720608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2750227510331977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8479569840063579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1826779797175764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5316656738153314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7138565331937254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7649048663582736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47031629773374156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.605710438999442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7253231212230489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07229763799590438, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5584642892722707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40402873067241274, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9046490559325561, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1059061952928473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9166593245131809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09480654497169624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.006248396274414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2081476308743585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.358685231617841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5990281877594997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2261422018756702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2546698077511478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.378545607291018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06218778108584466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04950567308247332, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43299209665245575, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5481574011093857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3417270461397974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41769160277807843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.677994125430061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9310260835111803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7039575425063194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6463662207276526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5098165230304075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4354489575363714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7661659207249933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20417892984824526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.794894886208241, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9348242006954384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0311699817114284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30990074536874856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.298732644842553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07009350744621512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1585766133534965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.643260119308318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.05059255591683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7299739932755882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18633297750246158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8758713492919821, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5498342825146894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9779507310336237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16269809342724834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11577890192979834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7702185462916906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5477578011928979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22628585979018356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8294323584690844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6463662207276526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3682652048409825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3969958116547859, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.022180364944008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8362919581381205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.154997977965301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.012010552091607951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41769160277807843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4760836542518321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.107207554675636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2261422018756702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4163331284025928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.378545607291018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7620060017713589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04950567308247332, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9176851766066374, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1059061952928473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0311699817114284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30990074536874856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09480654497169624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3254817589904684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1585766133534965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.048990984071611454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5990281877594997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5828237580317086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4124194304618936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5068388493136105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24028365969292276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.378545607291018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06218778108584466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7246384415954487, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2517452751276779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4710943879092427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8659747226622682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22628585979018356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9270691884456255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1002570101058216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6463662207276526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3682652048409825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20417892984824526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6201172578420663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12378963525730025, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9871322997700531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8362919581381205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3417270461397974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26832337906891035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7003751882047027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6463662207276526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3682652048409825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7661659207249933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20417892984824526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2050326466727292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5557467274153998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9176851766066374, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1586143052531437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4710943879092427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5368044337418361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.014506509945302, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4185478713617803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.44651609839567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33875397584810973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12378963525730025, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1586143052531437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9793986880984227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3417270461397974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41769160277807843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4820890183172035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22097928034483766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9649188023735378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8294323584690844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.920555844612124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3152620167109854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20417892984824526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4115466528597737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8758713492919821, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.942302235482188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7849906965207374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4710943879092427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.298732644842553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5571760599346208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4799412971103288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22628585979018356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5449537824090855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7039575425063194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4185478713617803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8522637462392996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6270393937469463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5903834398142618, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8892229886141825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9166593245131809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.275604154316055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09480654497169624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1366091897406235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.006248396274414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2081476308743585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.358685231617841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5990281877594997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9958759082450045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4910947881674106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9956648932736245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7649047030939897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2546698077511478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6574448901754926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06218778108584466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04950567308247332, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43299209665245575, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.142275248969821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0311699817114284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30990074536874856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.298732644842553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4224066511890472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1775822029466061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42670672849095137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0938094159718763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5466364556361758, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6456101221425666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8758713492919821, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5232912289123486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5589908751078834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.543756947839501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0625737871450092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.97061672240788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.416730955501942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.358685231617841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7039575425063194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6795097558091391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5594958324522568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2261422018756702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2546698077511478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20300322645072927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06218778108584466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04950567308247332, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43299209665245575, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1059061952928473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9166593245131809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.298732644842553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1828347697013994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02689193130440401, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7580748097238508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1934313586736554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.642938499568686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0375247741767821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09271569807080626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43299209665245575, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6642031183028725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6379370065505112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06355947223383196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.006248396274414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9988960703707682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.358685231617841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.042622663854118614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4005784486666607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9607210931828527, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2546698077511478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.378545607291018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06218778108584466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12077713261477889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43299209665245575, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1586143052531437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22830389975508614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30990074536874856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.298732644842553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26321726160208714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5922350210646974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4851410432683456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3332764278789013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9111134695275912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8758713492919821, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1586143052531437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9166593245131809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5324876583514486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.298732644842553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15607256058496755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30063276356910007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1585766133534965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6857386326614978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8294323584690844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2261422018756702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9410827623857206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16812690784174467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6260919984187963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6268496306410194, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.022180364944008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8672809591674939, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3417270461397974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5226866397490415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41769160277807843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.139852343906962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6445193392778791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.006258686519916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8360620824540135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6126495853056613, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8864516558317023, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2750415978493765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7661659207249933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20417892984824526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7620060017713589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932712216464279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9176851766066374, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1531479199227939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2273497130488313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09557276806095988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45219193900646315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1622523579994417, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5485497850755046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8857563345396299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1531479199227939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5249156949920639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2266106709468207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41924022300751135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4871574545803866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4598432573642345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8346647850922293, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7570030915062593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1557905880331119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3773936174276989, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8998252400141553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45219193900646315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1622523579994417, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7296955877980599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3935939896023067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7370407698916754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26564056965609606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.358083613446201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1531479199227939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.476165384595378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3741212215253558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2273497130488313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9955758457714274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5868141016903288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09557276806095988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45219193900646315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6108298273542998, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4833984429797531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10588522108589893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19069874394447234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1531479199227939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3688437959280374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4598432573642345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9432308884028515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.860626863874948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12749548287471885, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1622523579994417, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.530575385251775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32570060783266785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1452720547048323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.76827130556321, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1531479199227939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31826734856110017, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0354033799981393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2273497130488313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09246920033533046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5090044554635336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7987902042573778, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2759289658830132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5485497850755046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0386200156749128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0550468225445373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19457466594219258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4598432573642345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2438862872826593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24993165617588128, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8998252400141553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40955881216869655, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1622523579994417, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28779329284950705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0842144922134276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6049527579570745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5216756715127544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3194996280017024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1244277700461685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3616720044184851, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34932561471949075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5485497850755046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5445866944085828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9634987626669756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9348323371964663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6425408529675731, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22391951435749663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5254496981390604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6394476049303828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33985494763501145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9472450457302051, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3690990357477926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5264560553869646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6684471166939723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2922701699590497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2857000114995192, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9788806728529463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5485497850755046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14401197291518825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7459859089927097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003441313066313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7469670023209629, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5751876790765056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6452237600922796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6476402290700938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8998252400141553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317007713393741, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5485497850755046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08484067744809826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2931181484570526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8034834856088797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003441313066313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4598432573642345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.850609302371114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5751876790765056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4151738004099569, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.207490542035074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8998252400141553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6551125122922754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4751865237583022, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.314144971933479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9529157324469884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8244160289333442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2273497130488313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4930053454349288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5485497850755046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23985846023051102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8034834856088797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.939824151471843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03827742186047711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4598432573642345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4176413250862643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.850609302371114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5751876790765056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.187640238016038, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7715229836254512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8998252400141553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4730525696415734, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2357974313266647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.707139638072895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.271311301986369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5147871236737147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003441313066313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7930064737419804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5751876790765056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5173953573682948, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34530756701964127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7512397815220564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4415069282244677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6585969212599028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4429606037454847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.231921057476497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36562333961765753, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0823930100504175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08187499101533749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1531479199227939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3240337984162105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823948644160416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45219193900646315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9581095555730933, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4113901290843079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1531479199227939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.500688395147715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37656762420193335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9887654937968002, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09557276806095988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8211577532350081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45219193900646315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.422353076885044, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.772031564371157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8034834856088797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0333154741517547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6163109557177455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4598432573642345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.850609302371114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3180115236142615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7715229836254512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8998252400141553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317007713393741, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07122197526724028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4950777354709146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6642869190268192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2273497130488313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09557276806095988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45219193900646315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9696014885727339, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1040213752422776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0725131092727107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.316534902513667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.430713922754135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44695030336512853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3123522489926245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.031868898258433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7758387073735347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4062878117202633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.569782179502212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.398149690336131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1958381059831282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46926820318815554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7870970064687837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27694058623057954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39794484603923513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6822087360478126, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.452284919163857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5477725293075271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6650373117063695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01579428241731022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5325306094416566, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1221588585018187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3729494627336356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5495514542816253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23722690659948148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1128976957395259, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20391416853983535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7337710715671643, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31314198413525995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.762485245989436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.138744697660956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.162250190116577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7317793862995736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00511956202563657, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7467983557409794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7384279341166909, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.971413450869768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.65710555958165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.845934581238754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8422529377440038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1040213752422776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5067010886428018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9918516311866767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5038654767754385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0725131092727107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.549303335155932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5985357544433394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44695030336512853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.384648049356301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.023040721280787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4062878117202633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7028678828434934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.743417963794762, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.398149690336131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46926820318815554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25808155936142785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27694058623057954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2026394856588125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.022917194588324308, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.016701174385537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.353071590004069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6799439205812368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.198937267016931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.192770471000907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.766630267123605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004985385520203556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6981436132060904, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0725131092727107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2145922932618998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4598794837996942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2956097497904735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.023040721280787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9662128669512728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7127721206557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6856937989569576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8932667911387362, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23722690659948148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.138368580845998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6694841736626389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2026394856588125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17874621968743232, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0725131092727107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.549303335155932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5985357544433394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44695030336512853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6715171573938101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.031868898258433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.321575438996841, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2293154140817517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5990955409620741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7470711416465956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.569782179502212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.398149690336131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.240244429148739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.196885189209794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27694058623057954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2026394856588125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0725131092727107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.329332525562046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1509189076357984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5310585892323261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.294923039839237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.023040721280787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8188315307022525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.398149690336131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2519911859764905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23722690659948148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.138368580845998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6694841736626389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2026394856588125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.548969506659085, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5933319039190172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32680297782997325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9751877178581463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7211468334310109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0499176608022798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039832938476026925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5574353039907374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2517019169124066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7494128457845728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1564871757561663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2995134938443096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10705241593114083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1448349151266672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8476250982243927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6054749737957196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5521951868724817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3777330261224307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9862087114064639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0695551812530844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9659806553650938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8114471690839838, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0578154720040112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43005285508225877, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7416391343901703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3644348863863254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6209419904061346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3054026284776496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8832227125185672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9862087114064639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.025623001595566824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0695551812530844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8581272616766307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0036863535191482754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7447191609522983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025272544647849227, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.408437427529615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8476250982243927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.476810843361825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5521951868724817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3054026284776496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350377299238963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9862087114064639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13898713402595536, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2243137756117768, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6040683168532172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.048810229368012464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7447191609522983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025272544647849227, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8349113607419609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3644348863863254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9020575167833444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7847914026152161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5521951868724817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3054026284776496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10868577710141858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9862087114064639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0695551812530844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0036863535191482754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46687126543995844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025272544647849227, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5574353039907374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5389375329711954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7494128457845728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1564871757561663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0989675851602003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2995134938443096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08655434637704124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4343333532634799, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5529488450797289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5510459755280951, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7560114673296331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3026734408091725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4114708572778607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0193020903076375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1564871757561663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5796120729312269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9269773131044851, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5980851226073838, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6686070070830572, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1398004008387965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5797087870366915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2200023841478602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3145441240642188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1903543919481712, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5574353039907374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9598216182228927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8795226170894546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7494128457845728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1564871757561663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6674953052867085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5796120729312269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.51147918682535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8851267092006778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2277060432633255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.212336036323438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.288407751751656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5419246476692166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0941980048672786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5574353039907374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9598216182228927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7494128457845728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.371267039002853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5796120729312269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37646385642765073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10705241593114083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9860465587957079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1398004008387965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4747152798461225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5612819856332378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08949493934633032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5585373862944434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8476250982243927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3644348863863254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.297598341353286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3460723145630913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5521951868724817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3054026284776496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23872167045365478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8930269272374991, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9862087114064639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0695551812530844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9413235499340321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0036863535191482754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9832323835448973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025272544647849227, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.783574488124634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8476250982243927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4222539766487055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8062596693465764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1564871757561663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6724327253899589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6674953052867085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23723596132960562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4702661850366696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10705241593114083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1054375755727568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9302547051967429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22379486740326016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2143237683777761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0036863535191482754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7447191609522983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8476250982243927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3644348863863254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6989436318620257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6647338546314558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7055682653771926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5796120729312269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2866512023414556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10705241593114083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9862087114064639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0695551812530844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1054198207688375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22401995802578178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025272544647849227, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5574353039907374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2517019169124066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9363361873335638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8580480468403666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5521951868724817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5557938663072443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7845384543233296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.512889412944959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1692246802656427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1110111708284078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2716153994404906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02455135032625322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0036863535191482754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7447191609522983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025272544647849227, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2868757805586997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5574353039907374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9598216182228927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7555185603342902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0193020903076375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4474580714804208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07259580069659344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5796120729312269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8441627146454315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21058803047155183, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3486224477681274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4787282732619902, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030094126552682787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5484844862495295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8176029414188712, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31269591106440386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5419246476692166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7646651097873476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6502133675415117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.191973101590871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7408532679362936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6236630733889004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24738506091599405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2994528058425345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0139124687628613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2643791110507396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36736363943371997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17700193307136713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07634730719164476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35628549414075056, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3188937863075957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.191973101590871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2994528058425345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5935267207706532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.657869695116465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5551988054127772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0725382083889685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1465920174667674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7951886913454015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23333218452102514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9086207206209631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6502133675415117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.191973101590871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4023519840711218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6106510325891286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2994528058425345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.017912096167986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0139124687628613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0725382083889685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36736363943371997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07634730719164476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5812701938534395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6502133675415117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0889965724575027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2994528058425345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2979282610372214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0139124687628613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0725382083889685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36736363943371997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33356752489883373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07634730719164476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6502133675415117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1640163972638335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.057208712013415985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7710601808314297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2994528058425345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0139124687628613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0725382083889685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7551976863963712, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07634730719164476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5889257789423552, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6502133675415117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.191973101590871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6195757577088317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23362055525105424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0796768271119261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9269280361508094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0139124687628613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0725382083889685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36736363943371997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07634730719164476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6502133675415117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19381105537822735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.884091900058437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0396799282462075, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0139124687628613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0725382083889685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36736363943371997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07634730719164476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6058001289803667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
species:
  - id: 51
    best_fitness: 10
    last_improved: 71
    created: 44
    members: [10000, 10001, 10003, 10004, 10008, 10013, 10015, 10018, 10019, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.0472831524167017, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.780741987819489, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.40089416500632913, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0499060746258384, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7769009123040679, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6043195933945423, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.686534599188449, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7196043161132235, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5060425482534208, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6880461398009458, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.06141978196333492, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.06919719644654665, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.36493810138648436, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2516286137690544, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7396993344652512, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.648622104705771, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.0022657142577133804, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.05411701986202905, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
  - id: 79
    best_fitness: 10
    last_improved: 92
    created: 67
    members: [10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027]
    representative:
      id: 9925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6566181393031085, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.6626422032350052, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8763416979551828, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2218671454667882, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.742568316781063, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2928707246763902, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2321480022346678, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.5341406045824866, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.612735067375076, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.1239839662681667, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.991776636925549, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9305953331412409, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.880654425300937, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.343697097692489, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5373907290514905, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.935552106476553, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.31956989545412795, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.09151263808749488, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2057490846282759, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4701098863627885, enabled: true}
  - id: 92
    best_fitness: 10
    last_improved: 83
    created: 75
    members: [10028, 10029, 10030, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10042, 10043, 10045, 10046]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8134707527763446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3934326590702074, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.1195217310507775, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7948297383067326, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9365149164600757, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5049994782294391, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8956168968231946, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7167001676775575, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.747757228970847, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.33340377437020463, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3932511114485648, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6183522032969366, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4201317121688249, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.12833994273307492, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.7462600589191015, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8674519995954444, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 89
    created: 89
    members: [10031, 10040, 10041, 10044]
    representative:
      id: 9954
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1586143052531437, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0311699817114284, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.30990074536874856, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.298732644842553, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9297674759381096, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.09553170213667878, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7445493516044157, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1585766133534965, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5060175689945497, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.2013091107685683, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.8294323584690844, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7417956594034452, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1341961023540237, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.588479710190035, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8234320608523026, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4572436890891487, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3618959842860218, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4282006692174386, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2929223067927358, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8758713492919821, enabled: true}
  - id: 116
    best_fitness: 9.940481363346667
    last_improved: 99
    created: 92
    members: [10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3666712891652926, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.916750433746742, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.16065304635359556, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2179305099319695, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1545406179269042, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.703671541232697, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.352064047437408, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7146154839986003, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.14565236957325817, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4363240246288116, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.8140899713054948, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0485887104810225, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1556784758554433, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3477086137759432, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.07606860142699111, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.0087796625293604, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5811625161113335, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3350307891622766, enabled: true}
  - id: 118
    best_fitness: 10
    last_improved: 95
    created: 93
    members: [10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0166660305170597, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.601246579636746, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.587225923229758, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.34428319370493, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.6646773695408914, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.0540423662049143, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.07712553112313547, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.797291689865706, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.11916215315632106, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.316271450841391, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.1040213752422776, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.727784355363249, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2556245619643487, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.24157657657347775, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7870970064687837, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.855268376538391, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.268230599095426, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 127
    best_fitness: 0.7425841076441297
    last_improved: 99
    created: 99
    members: [10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9983
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6502133675415117, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.191973101590871, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9671080013876692, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3002080747362884, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9842718990802205, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8490839811775028, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.085754805938099, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3532064232103256, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3279196768044582, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.2994528058425345, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6692646895428704, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.2218327071981863, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.0139124687628613, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.0725382083889685, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.36736363943371997, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7121976757733179, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.07634730719164476, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.12423282858706564, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.1417774338569666, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.699065428732823, enabled: true}
  - id: 128
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10002, 10005, 10006, 10007, 10009, 10010, 10011, 10012, 10014, 10017]
    representative:
      id: 10002
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.1853905090339643, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.28401848746935576, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.329960181700537, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.708697042448367, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.40514006319502993, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6757787216503232, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.26709886493239754, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9500807398124834, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7200817542359823, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4460914768459938, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4967339463072857, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.13710481450566553, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0151746030425044, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9842302461375667, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.5176798263521056, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2957002274386579, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.735672955314755, enabled: true}
  - id: 129
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10016]
    representative:
      id: 10016
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.4719247689439023, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3925974163734804, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1241462151638837, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8917297256986132, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2890742485141526, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.25760320648109586, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2283464344663274, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.7189856247636337, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5297231423854203, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.600665695861539, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1296275608018052, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.140083327847626, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7536045269589482, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.067865301885745, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8618424864027143, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5264502029253104, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7480935959394268, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -4.008202361619051, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.6827526338310728, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4454785404377275, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 288
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7450285932325629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29810246176020216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38289805491703466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6727929784595734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39743810834447935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6992993026017628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22892646277614234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6755941919183182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.882514416299851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44071864556407636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10139845274902348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.475931281111238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3298627397698392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8105354071549479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06925076173372435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3424792703837971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41443566564385725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6026628163810188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6894951991928151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1462340032552656, enabled: true}
history:
  - [0, 0.021009251541871433, 0.0002911567176472695, 0.0021909050531427996, 0, 41, 3, 6, 20, 0]
  - [1, 9.943448128752902, 0.2287558987215355, 1.2915380137702706, 0, 196, 5, 6, 20, 0]
  - [2, 10, 0.7537793596050862, 2.2115171208125157, 0, 288, 5, 6, 20.01, 0.01]
  - [3, 10, 0.7386296532822566, 1.7882560479354248, 0, 300, 4, 6, 20, 0]
  - [4, 10, 0.9476517991292471, 2.1506811665437717, 0, 400, 4, 6, 20, 0]
  - [5, 10, 0.5883332066704768, 1.834756632668093, 0, 518, 4, 6, 20, 0]
  - [6, 10, 1.50120477164516, 2.832585927290656, 0, 621, 4, 6, 20, 0]
  - [7, 10, 1.2564767385868498, 2.348745980652442, 0, 747, 3, 6, 20, 0]
  - [8, 10, 1.3050615181647345, 2.182203714809384, 0, 868, 3, 6, 20, 0]
  - [9, 10, 1.6702863099514564, 2.3999908305264412, 0, 948, 3, 6, 20, 0]
  - [10, 10, 1.0574770659435186, 1.9374371507837582, 0, 1063, 3, 6, 20, 0]
  - [11, 10, 1.222208613748541, 1.983580465315625, 0, 1166, 3, 6, 20, 0]
  - [12, 10, 1.273427985795787, 2.413756426651987, 0, 1252, 4, 6, 20, 0]
  - [13, 10, 1.2411218246838909, 2.397844372345745, 0, 1327, 5, 6, 20, 0]
  - [14, 10, 0.8912899341417677, 2.1314259228493206, 0, 1425, 5, 6, 20, 0]
  - [15, 10, 1.3194902710517362, 2.2460089568352015, 0, 1500, 7, 6, 20, 0]
  - [16, 10, 1.185693728614006, 2.23074549592126, 0, 1604, 4, 6, 20, 0]
  - [17, 10, 1.3826044477891692, 2.337713852022561, 0, 1751, 6, 6, 20, 0]
  - [18, 10, 1.2824714931694914, 2.35612239569281, 0, 1800, 6, 6, 20, 0]
  - [19, 10, 1.3538861964313569, 2.4684893210163343, 0, 1900, 8, 6, 20.01, 0.01]
  - [20, 10, 1.338752465762623, 2.2797820878218213, 0, 2000, 7, 6, 20.01, 0.01]
  - [21, 10, 1.6571965283421548, 2.6202267098031835, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 1.6379744525431383, 2.685867422724036, 0, 2200, 8, 6, 20, 0]
  - [23, 10, 1.6041861907262884, 2.5898588906930495, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 1.762548400821561, 2.719546843705372, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 1.8038149926821774, 2.7807097295169036, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 2.1888708929825778, 2.990037999218603, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 1.9287858456008522, 2.885694959354938, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 1.4862941334906743, 2.6581208404788796, 0, 2818, 8, 6, 20, 0]
  - [29, 10, 1.6447367826616608, 2.7464222173668653, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 1.617946410707617, 2.5365095276960354, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 1.2654517978171587, 2.213178686783652, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 1.399401886689142, 2.2881217384474226, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 1.253708531005714, 2.2614797221085507, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 1.081865621909175, 2.0847540427311055, 0, 3400, 11, 6, 20, 0]
  - [35, 10, 1.6944142928599684, 2.4859440013718888, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 1.6263885656578285, 2.730314584717197, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 2.225242490694407, 3.146198128710574, 0, 3700, 11, 6, 20, 0]
  - [38, 10, 2.139048596438098, 3.1653033988655825, 0, 3800, 12, 6, 20, 0]
  - [39, 10, 1.5172918373646604, 2.6973371168143094, 0, 3900, 10, 6, 20, 0]
  - [40, 10, 1.7950519536244363, 2.9474984150664993, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 2.2306590500371546, 3.028849581553672, 0, 4100, 9, 6, 20, 0]
  - [42, 10, 2.200102232438465, 3.1446296570313836, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 2.2156809204607484, 3.1564280266973253, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 2.0051994788174934, 2.919320666910309, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 2.00616438362963, 2.898806235683267, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 2.29763809061908, 3.1611718350037448, 0, 4600, 8, 6, 20.01, 0.01]
  - [47, 10, 2.224856473037808, 3.227618322632743, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 2.500395041051668, 3.2741771583967276, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 2.3161892268616753, 3.2581563738161323, 0, 4900, 9, 6, 20, 0]
  - [50, 10, 2.2389024261623063, 3.3182733699522537, 0, 5000, 8, 6, 20.01, 0.01]
  - [51, 10, 2.5440382557214316, 3.439296082602745, 0, 5100, 11, 6, 20, 0]
  - [52, 10, 2.54718651946937, 3.3000439936768684, 0, 5200, 9, 6, 20.01, 0.01]
  - [53, 10, 2.2940344533616366, 3.3514202671323137, 0, 5300, 8, 6, 19.99, 0.01]
  - [54, 10, 2.959351655498606, 3.3017697647544626, 0, 5400, 8, 6, 19.95, 0.01]
  - [55, 10, 2.593555990027921, 3.4200726942227426, 0, 5500, 7, 6, 19.96, 0.01]
  - [56, 10, 1.8002278848142366, 2.8842871564560597, 0, 5600, 8, 6, 19.96, 0]
  - [57, 10, 1.8424964538763127, 2.6938876161840515, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 2.031456468586949, 3.0637202575595373, 0, 5800, 9, 6, 20, 0]
  - [59, 10, 2.046152720738914, 2.8782737954979507, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 2.289848912071192, 3.0416313885546424, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 2.2311076044069735, 3.1046037460781615, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 2.892323538541832, 3.2659598473415077, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 2.4662052345141974, 3.1976752320026955, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 2.2981865410745685, 2.98820309917118, 0, 6400, 7, 6, 20.01, 0.01]
  - [65, 10, 2.2381916778931763, 2.9780602667864966, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 2.014084012477274, 3.054517634944488, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.676711714551119, 2.647130548995839, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 2.050058360340968, 2.793330326661978, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 1.7179083479449622, 2.585143427784971, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 1.793377708899142, 2.9121698299981653, 0, 7000, 11, 6, 20, 0]
  - [71, 10, 1.8825868295739536, 2.7329143053279914, 0, 7100, 10, 6, 20.01, 0.01]
  - [72, 10, 1.9851380966300838, 2.8023624244225998, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 1.7931288290869076, 2.68485491816534, 0, 7300, 11, 6, 20, 0]
  - [74, 10, 2.374485079557852, 3.031520772470572, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 2.0001853055261423, 2.5621067745740254, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 1.8774777101269295, 2.689577484510535, 0, 7600, 12, 6, 20, 0]
  - [77, 10, 2.3251031599478025, 3.030371173176633, 0, 7700, 14, 6, 20, 0]
  - [78, 10, 1.8405528460955467, 2.7794128336129025, 0, 7808, 12, 6, 20, 0]
  - [79, 10, 1.7041065463464602, 2.9005182019382736, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 1.7777772608386326, 2.7339125640647297, 0, 8000, 10, 6, 20, 0]
  - [81, 10, 1.896404553033722, 2.638099244446583, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 1.3677990668787743, 2.503733770900151, 0, 8200, 7, 6, 20, 0]
  - [83, 10, 1.6910525700468495, 2.6128951953838895, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 1.9479725231401417, 2.9578599401499086, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 1.687336803825059, 2.8836270048152763, 0, 8500, 10, 6, 20, 0]
  - [86, 10, 1.4544740109579462, 2.721331382149239, 0, 8600, 6, 6, 20, 0]
  - [87, 10, 1.6244318902298167, 2.8136739567806632, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 1.5995478268708365, 2.9292509251227314, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 2.2313547668863336, 3.17701183481786, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 2.323324510182253, 3.331861997871919, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 2.281318283732434, 3.2820242138966864, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 1.7809319790444211, 2.8932879074847464, 0, 9200, 10, 6, 20, 0]
  - [93, 10, 2.092025271885083, 3.0553877536601064, 0, 9300, 13, 6, 20, 0]
  - [94, 10, 1.9403888632307373, 3.0814008986122827, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 1.9545790461832349, 3.1803948141211573, 0, 9500, 8, 6, 20, 0]
  - [96, 10, 1.722824404759045, 2.900407000030444, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 1.702238287772363, 2.911009589870787, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 1.9716714916532474, 2.911998385112873, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 1.7804782450223218, 3.0129399547764004, 0, 9900, 8, 6, 20, 0]
# checksum fnv1a64 c8a69b53e3f78c08
