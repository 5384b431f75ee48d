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

rng: 16549174464332027100 9339211838503966530 13209555412166476702 8434055070468431135 16931751695404989726 8863032672451267122 3233678226374849657 5825516846215460100 9748456380696604975 826016936909356453 17394001289028864501 11268984134840154202 9398311112996155788 7335852971445329506 7437075235383476447 11602007017785097100 13581194184803931891 8956492724278179008 10482301703768294531 12182861222632642881 14618416332048856270 2378172254540706021 73994782852740092 16198661349679644621 133503700886482105 16370581909752440840 2375527145965149169 16042045453727203668 12981983013097645535 5342584660280821526 1152508784638620916 3688220652246382439 5613927144611317306 17558282309540803307 219921855251815102 7206167721185162641 3994877060869494036 4463141467687836544 4999448472878887582 10569307333719777869 10972744417739585441 12847555752734918550 15874362072346130709 18201843139183359281 2063024050386913997 2674345349599990441 10208722059610689288 7445835504592829214 2589997751365007917 12430683220625934069 15214947898760393097 17522898899975045955 17090839807625230579 1873317592876870528 15778838316596327629 16654892465699907667 16070208476989845442 18214791906228706254 8554872370323969963 5854806157097537774 8675652835833634345 4284109388426571634 3490544637956811513 11196334887154089575 1428407020433077525 18116879109646358319 5124727037221003748 5302214863839282704 17345327630258356532 11955276073850472408 126803845121574731 2920259330345871965 7570800872380021466 2869052740104117686 9615410402133149181 16304850344194190687 7380215917329830180 130438976314932307 12351628352359384596 2566685184867447498 17322611935499017431 16214092152039069520 7034281516246918755 11554823047708292941 8646414017758565293 12116439183049314330 14361734643348887084 11693261424361223664 1324455278633647262 7234667778298867885 14913429342335782546 476850468564873173 5274078530119912721 17117846139155921883 15339808181700374060 7058469426786832126 10227422840103035116 16852864574752235285 5174389908373440729 2753921047066228057 1764018403213580509 14731320122237531211 6583897965715008418 12324209007357029862 4442408668416379099 17183682808160469706 11924357248658985369 17478830183064792509 10873434122028655771 13737005045055769963 8053544086090142258 17961749700480346417 2117782449398633339 10780863901330206454 17665646165344878026 15035884968628938383 15524340628976176448 10233985528820925201 12740921917397696148 14961548354303008918 16375929690887869103 11124714140012508229 12926307413647894039 10096487409402192565 1160554610707663863 6863530165185345353 9552702418137612466 4277845467030991397 3110824471509405238 3993353207804552030 15238882567051586741 13710147421568882072 13293917945121791521 14082895692751518443 8794781890217584219 4278370286149592955 7196249537215065014 7935815545841582194 4859391018201297095 13918748529765212936 15990538261791121483 13621183673189622844 15645014307671028847 2403157273493217031 1434380206521760933 18070475429633536099 12956041449521490622 1376602535617192364 5438335360342139093 14338729384939784080 8370942021736753472 595303642421412636 8335438166203143335 10702081336376962875 2380455503680907715 7370405163697858736 9339117078191725628 9694358196298364462 9957667857236316134 9016366940548588016 2406481245001585854 12849443527987447216 4412137972956013603 11059633871364773398 1794076348520737480 5763977315505908571 6364795626624737838 14060544605959863694 4664030446938009901 5518488603419874495 5033694064830596857 8380040586319974505 15601797718897645713 3019884064377044769 7195095303782709300 15268880315859435010 2210049669104227991 3662616619921281991 14076514815475893390 14771701017755974679 1474677997831087910 10538333964941580033 14054299030184103192 11965420241637010453 6601033471508182482 6904670351929539201 3237210970640864096 9598585902941111102 16272327058546980094 3738208717281332242 642269929413774829 14623236181075575672 11096925349097345603 16889575315944605824 14897530188173447032 9987780571181241320 207211478605276159 13061147339236386235 8311381228101647968 17929285786932333927 13023147536616705050 4519511083660286500 1354241981751268936 15312973357816163819 2235730996152090628 9290698047223907830 1088073349235046984 6301271753352846059 13467509933622505336 14687824098832560097 3246539589160281283 1659248810430033322 1357522153489132951 17255321052080418316 11389962015614515341 17843189529258599033 8165724288242421667 6494152774195999203 10642207250122019912 1396921245833920290 12744676589228475999 17834913316418972404 16232078914381985370 16554835752919897918 18005882729558829432 1728302048305923772 8154868837032208298 665671159478452605 10426060752166517278 13314921734087651280 6946565329422433076 8568586722477316286 1071783740058247352 16597696569861482694 16031798315233215260 10942753281568028512 17789449405955331753 472704436157575720 17819235211432064580 7663999740679806499 10089952583881929975 10276308943481568176 13113336857227201768 10337357475898050106 13315776697156968607 9429597899769503899 9903177931549634950 8983376201353941184 1183306586437062414 9604595910583719363 7623950983852307297 3361002799639707377 12380369857200700675 1380561460247168076 2659770568894627716 15546905539153707669 4243759666244587639 4557735497819214723 18309460520541596756 9855976402534897854 1563770378148849785 12572900543256361673 4448723003643802990 5016774387740360500 16364868943678837378 10389415658276191288 5014930191648843336 14805687876877670180 988439528668896047 3963799980491124706 130710960282365394 7699752971436943767 4126181898800598241 8636928318598774843 13309814473306108541 1580980888935713166 3795986407118108978 7361761003715359712 7974441308145756366 17643070449552358875 4294828208652980371 2309130670418805328 1013791998922816629 7927970340855048390 5565867174842223770 9845026798337178088 11920655736812081837 12243172496849698577 9476978764723757975 9717017665809045943 7600009300435588118 10163128485170504614 14609878491441645024 9238095836348258236 6040108982989775829 15268034627575890774 11516443771637100029 12704340032879987104 2166903486840862572 11757982792041103760 1509410880116800832 908758536628180541 14247007122613158636 9023476349935404606 14317622057748842785 18248435700638766576 7982881991400906091 3547699612668769777 13904042397256463705 9374342158678351358 6039797776484795522 5766169626209059550 4
next_genome_id: 10100
next_species_id: 110
threshold: 4.800000000000001
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 9, 14], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 6, 17]]
  splits: [[0, 6, 7], [1, 6, 10], [2, 6, 8], [3, 5, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5286989755632483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.286813288628837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0206957383804525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39613431351472084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1410173640447203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06204300145779318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.347148587757767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9023296643138103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11229643216091933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1963448301005488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.665544600830427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8123119389537256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7842739556489047, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7209881350603462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30656143408627756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6502033619768657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40519416991638013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7257781230145546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46955526694699923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6130165473376463, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10521805084413119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1410173640447203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.629846257162417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.347148587757767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1242150081627667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24243339822603438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0220869716503433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0776473851815402, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8174689346486504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9563755799625892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.886293723406979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.015203370871803235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.040292238234565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3618113851532885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19411165406693023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4392501220683336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46955526694699923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9563755799625892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1533833674168603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1369844359089678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6502033619768657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21805877569352122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3314726847050648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44345214746170036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3833203968247146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0533602096332424, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3787485268749027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.722892890567338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6793445104997042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.347148587757767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386117500036454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3314726847050648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4679995778406991, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5017058911510622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07194212455866672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0533602096332424, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9477545973238515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4019121186131343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15407932103994695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7300435586049475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6039826734938305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1620276674568761, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7382257487799495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30656143408627756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.640725880784537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3619882503131058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49049339978489503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2287990123842843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5144262050062004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.911383920302683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9406292084711065, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9650720247118698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7106535580808573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5607735146334483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.640725880784537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2287990123842843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3833203968247146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9312086771123191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5667791316594026, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9563755799625892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.692108360933115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30656143408627756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7542313847338955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43835002223293446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.178574690717255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0699672118574803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46955526694699923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0533602096332424, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2545973202815666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.004904774112327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.015203370871803235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.055588577220753166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0254917457853483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0220869716503433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09110568170505151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8174689346486504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.512354957940576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.456229602220129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30656143408627756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.297695682563175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3619882503131058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3023339886293068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0206957383804525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5144262050062004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5703332213459349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40707017957679104, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9477545973238515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15407932103994695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.012057222748591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25608432737577813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0220869716503433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17118404559327588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5286989755632483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5973019760141192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.286813288628837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0206957383804525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2525959487232887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3997852706162854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3397132278749203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.620435038403977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3716119513397897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15679922750049644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19972620273257924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7859627655617274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.125324533698164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.286813288628837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06490986992978105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0206957383804525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7795998257558243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25128278513098584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3997852706162854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.015203370871803235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.175544413163762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3618113851532885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.095772848683663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7272965361077284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6305062556142205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7333855518801053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6793445104997042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.915979762528783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2287990123842843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29039676413414717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37524112826563766, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.006384075313086379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6220390210667093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1369844359089678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.640725880784537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7907482949739757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8124027330152894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14896791484120897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7515195598091869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7118306916581982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10020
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
      - {innovation: 0, source: 0, target: 5, weight: -2.0916526270589513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7333855518801053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.286813288628837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7163901667393615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44345214746170036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1404138355731463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4964495381519495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9477545973238515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15407932103994695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18733907452229337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8444394629416613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0220869716503433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19412690326055654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6644140429310789, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12953539220625931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3997852706162854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.629846257162417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.347148587757767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7907482949739757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5825069113289487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7662327479991289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.662381384428299, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7118306916581982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.512354957940576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.286813288628837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.123891797807167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5650811577229888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5910868443360182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6101151810133238, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9650720247118698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.173886188679268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6793445104997042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0206957383804525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6234680981348628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9234873457797301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2475943893090276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7333855518801053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.286813288628837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0220869716503433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8322996311369012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9622453596757609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7842739556489047, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9650720247118698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7873860263095147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6793445104997042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.640725880784537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2287990123842843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7703397038514799, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9650720247118698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.173886188679268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03923834491020517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.640725880784537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2884924671169775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2287990123842843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9234873457797301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.165032154476768, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6805974666680537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3997852706162854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.286813288628837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.329616328039055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7907482949739757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7662327479991289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8123119389537256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11677489415888853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6220390210667093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1369844359089678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.640725880784537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7907482949739757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41945889071633313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7662327479991289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8277534018354119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.512354957940576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3997852706162854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025928134129018898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4822766034685644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15679922750049644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0206957383804525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14634029640516666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.911383920302683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40707017957679104, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0916526270589513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7333855518801053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.286813288628837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4280870501957232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1963448301005488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7842739556489047, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2751696334806129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15407932103994695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.347148587757767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0254917457853483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.352881529601354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3112977696518136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8764738968398491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2607599309724757, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2751696334806129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7333855518801053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.024685216639645735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.347148587757767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0254917457853483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6485272705103424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8123119389537256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7842739556489047, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9650720247118698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.173886188679268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9789476190633388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.640725880784537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22781766365936462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21262361700431867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8259046053326142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7788807695160882, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9477545973238515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15407932103994695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.297695682563175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42020747034883865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0977947174273075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0206957383804525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5144262050062004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.911383920302683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40707017957679104, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3779109547460187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.682079161884307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.286813288628837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10828424350068278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2601377759692618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1963448301005488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8123119389537256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7842739556489047, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12953539220625931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3997852706162854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.629846257162417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.347148587757767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7907482949739757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9427477587790223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7662327479991289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5045068774603376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02284938290702654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.368187257139172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.629846257162417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.879789900141363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11229643216091933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0220869716503433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10453298578786696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49068029059454543, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0916526270589513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7333855518801053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15407932103994695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7163901667393615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0220869716503433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6709954395047218, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.597598986866943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3997852706162854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30656143408627756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3619882503131058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3023339886293068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.095772848683663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.594567724097143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40707017957679104, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9477545973238515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3503600094403567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8739885619707497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9393123907341598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5533927982103635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41622343113266647, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12953539220625931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3997852706162854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.629846257162417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.347148587757767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0025506704526754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5825069113289487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7662327479991289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6974490839206529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1320438439501013, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.088183850447152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7321330761961795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5178200115808911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.712466452504, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6095548943841255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.392471883685074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9014559582734116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6418206520023251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7442495244481937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5523616877279481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.195192137236572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7717601045277833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.6012193354354585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.556678718690855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15307990156609758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4220920118854465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.2608080230224905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.909092441286311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35889851084640056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0151651236307555, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.071742588039602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22849033867526947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9483091790663836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0019473836540117029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9578760357144915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4156251680201443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33615165050068385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5044674318565959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.50289565955807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18086545053156455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2713308817340958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6830680443282879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9338635152562693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19101451038391534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9010599248850941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.379528323298322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2649577979770585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46467390706288686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8033561229606743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3326330677885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.222597444410041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.652675055563652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5858531631815344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1860193078530945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.015832981894569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0411988954907394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14642130945892862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.865581677210725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08531919565847128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8513366420923207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.19547694968031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9556588575501942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39559473306692117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4978417815554128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6177012692337248, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.780333360094741, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2736953641528723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9486264256782898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.052432870387204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.142354371240093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45652172263517343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.031034728210984408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.579310868191591, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6612952635528658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8848868774455534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1193306519341584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1474603342709399, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8047331547666414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6606777629378295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.657090589852352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1199222351252236, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.660343376125923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3749480299061032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.610681543852396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9221554237100977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3057371928430646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3574324459175649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8388593544139717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6295762673036167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2875729771193922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.086972798925206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.347961562600657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.510273134507375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.538812305497895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4652865318626789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5893637332637185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3392968038428472, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.2233887773023815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3108639180674793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23846844850597862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5144140981179783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6656570379688744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.022940351811589987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7471574476932192, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4515596810712852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2168790553338386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3058312938999888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9017838363377257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.058166526161021, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09778075787274844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39817267381023536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09708539011144846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3441443693015909, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.010647553775611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13460466314792613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4287376488003996, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6901648894425536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12701516026426787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2338318931684684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29924591357261865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1293063242843706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46191698851869933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5989593192221645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4452228733287135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5464994496135039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3485644991693189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1345461145857458, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.640512345115009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8297400321080228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.176870169708243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29143521978928844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4623649968791812, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7516738611157008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04112038703578369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0983771992897817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.274571697955583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8924655930070187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.467901482461335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.618823160584755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.160424495314669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.473775004696385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8473071331806183, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.583130149592172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.481368826874565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49800686600582317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10411879791159517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7655127030184088, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2010831869724465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.931817018129395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.036299797334949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10081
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
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4528659617636728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.036747943559419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.027899937067796587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3673654895260137, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9111008789839788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5518271541410522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5256379055621256, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15544550171765326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16415386662125725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11243265093790833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7521810814850904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.579328426387423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.930915681123159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.87467785399211, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4659637271024084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4247401195173165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.465583512666302, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18629028017562627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2709238850319857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5505544661909296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.995148609711916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.623495491218018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.792468148019613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2432423568488828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5881408886857022, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0229069964027317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6405521158967251, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.317663046320662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41979960543621564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10521805084413119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.040002880929701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9245040600560883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.714518843037496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.816231652781509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.095772848683663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.698274243068713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4870643520993103, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10521805084413119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.040002880929701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2775704578477067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.714518843037496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5126643118219962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.095772848683663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24135329188244364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.378037448671002, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10521805084413119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.040002880929701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2775704578477067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.714518843037496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.816231652781509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5533060128290883, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.095772848683663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8795547294606774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4513853776380622, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10521805084413119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8025571834766105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2775704578477067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.786509501684505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.816231652781509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.032317272854283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12010323481470253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4513853776380622, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10521805084413119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.331354255640236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3041053058887428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.714518843037496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.816231652781509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3186586524783537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.095772848683663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6725180519774918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4513853776380622, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10521805084413119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.040002880929701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2775704578477067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.714518843037496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.816231652781509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.095772848683663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03139806730057526, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10521805084413119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.040002880929701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2775704578477067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.714518843037496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9890516677361543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.095772848683663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.050352114484356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4513853776380622, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14232038659175558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.040002880929701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2775704578477067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.714518843037496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.816231652781509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.095772848683663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06817226726710235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4513853776380622, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.010162390764894294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.040002880929701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2775704578477067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.714518843037496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8122000182162796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5290975908952618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.095772848683663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4637970543213386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5432612622885444, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 3
    created: 0
    members: [10000, 10001, 10003, 10004, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10052, 10069]
    representative:
      id: 9981
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.512354957940576, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.5216440515976926, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.30656143408627756, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -5.480946624743043, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2267451447733877, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.0178630818085449, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.612260077682516, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2653064823547735, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6628145282888309, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2886660843584543, enabled: true}
  - id: 106
    best_fitness: 10
    last_improved: 99
    created: 98
    members: [10002, 10005, 10043, 10044, 10045, 10047, 10049, 10050, 10051, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9958
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.512354957940576, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.8270267559937414, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.03582358369815669, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -5.347148587757767, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5332838037961595, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1378336901886248, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0206957383804525, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.47954060027037554, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7547865072845555, enabled: true}
  - id: 107
    best_fitness: 6.97206426154896
    last_improved: 99
    created: 99
    members: [10046, 10061]
    representative:
      id: 9918
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.9727856218779163, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8093315671199224, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.44490028713273, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -4.947826655832368, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.21805877569352122, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.8939859472118834, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9713286096104246, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2653064823547735, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.765788423823151, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
  - id: 109
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10048]
    representative:
      id: 10048
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.322624097355936, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.071742588039602, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.920533633480917, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.22849033867526947, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.16542743363448387, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.943495775883563, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9483091790663836, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.0019473836540117029, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5925254286329503, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4620931014412544, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 317
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.272618746139762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.02556935078904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0082134764681616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44325988241058073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8225251261414397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32573872838540546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5481616347895009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2502301106244567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45561716691866455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1163313914839143, enabled: true}
history:
  - [0, 4.031207231365423, 0.05267276434467016, 0.4091144956442537, 0, 41, 1, 5.7, 10, 0]
  - [1, 4.031207231365423, 0.11737255110553571, 0.4831328075002554, 0, 100, 1, 5.4, 10, 0]
  - [2, 6.8944047585786175, 0.5802120370856375, 1.3559053474238352, 0, 277, 1, 5.1000000000000005, 10, 0]
  - [3, 10, 0.9432758076742739, 1.7386357028283972, 0, 317, 1, 4.800000000000001, 10, 0]
  - [4, 10, 1.852548391141048, 2.4939626424972543, 0, 400, 1, 4.500000000000001, 10, 0]
  - [5, 10, 1.4987039222874574, 2.1801639761738745, 0, 500, 2, 4.200000000000001, 10, 0]
  - [6, 10, 1.1511743915606891, 2.0473287126141484, 0, 600, 3, 3.9000000000000012, 10, 0]
  - [7, 10, 1.8420453779065342, 2.474790742832699, 0, 700, 3, 3.6000000000000014, 10, 0]
  - [8, 10, 1.5355444907037636, 2.324989669782391, 0, 800, 5, 3.6000000000000014, 10, 0]
  - [9, 10, 1.980403259138847, 2.1167193242279967, 0, 900, 5, 3.6000000000000014, 10, 0]
  - [10, 10, 2.0322231757774194, 2.4025585389476065, 0, 1000, 7, 3.9000000000000012, 10, 0]
  - [11, 10, 2.0506325255759377, 2.6721172926722816, 0, 1100, 6, 4.200000000000001, 10, 0]
  - [12, 10, 2.5448320182980133, 2.9866744152726334, 0, 1200, 4, 3.9000000000000012, 10, 0]
  - [13, 10, 2.309137449767115, 2.5134471080998764, 0, 1300, 6, 4.200000000000001, 10.01, 0.01]
  - [14, 10, 2.774758821209042, 3.094019352378201, 0, 1421, 6, 4.500000000000001, 10, 0]
  - [15, 10, 3.2936608851853864, 3.34129939042919, 0, 1500, 5, 4.500000000000001, 10, 0]
  - [16, 10, 3.0296862031610474, 3.5832677017994867, 0, 1600, 5, 4.500000000000001, 10, 0]
  - [17, 10, 3.6522501168255923, 3.650601390262011, 0, 1700, 5, 4.500000000000001, 10, 0]
  - [18, 10, 2.9409533833542447, 3.275022460096379, 0, 1800, 4, 4.200000000000001, 10, 0]
  - [19, 10, 2.7168508135740934, 3.2119111981851955, 0, 1900, 6, 4.500000000000001, 10, 0]
  - [20, 10, 2.4315561215925747, 2.887897682324024, 0, 2000, 4, 4.200000000000001, 10, 0]
  - [21, 10, 1.981632843677687, 2.290918103046395, 0, 2100, 4, 3.9000000000000012, 10, 0]
  - [22, 10, 3.222686214529553, 3.4759761642666724, 0, 2200, 5, 3.9000000000000012, 10, 0]
  - [23, 10, 2.8388217208796767, 3.0112816442025836, 0, 2300, 5, 3.9000000000000012, 10, 0]
  - [24, 10, 3.258459405614074, 3.463420662570967, 0, 2400, 6, 4.200000000000001, 10, 0]
  - [25, 10, 3.241182866577431, 3.58398477326803, 0, 2524, 2, 3.9000000000000012, 10, 0]
  - [26, 10, 3.4588852133091876, 3.4365762927097667, 0, 2600, 3, 3.6000000000000014, 10, 0]
  - [27, 10, 3.0231969971111177, 3.329107474965597, 0, 2700, 4, 3.3000000000000016, 10, 0]
  - [28, 10, 2.8932145999950696, 3.2987449920768084, 0, 2800, 4, 3.0000000000000018, 10, 0]
  - [29, 10, 3.0672493725066268, 3.4068573211536064, 0, 2900, 2, 2.700000000000002, 10, 0]
  - [30, 10, 3.381260187297948, 3.5652794035777204, 0, 3000, 4, 2.400000000000002, 10, 0]
  - [31, 10, 3.0306926563713987, 3.559233982450663, 0, 3100, 9, 2.700000000000002, 10, 0]
  - [32, 10, 2.866517639318771, 3.525324889851083, 0, 3200, 9, 3.0000000000000018, 10, 0]
  - [33, 10, 2.5691604160789057, 3.045287079394303, 0, 3300, 8, 3.3000000000000016, 10, 0]
  - [34, 10, 2.6424788431102257, 3.2169962384684836, 0, 3400, 6, 3.6000000000000014, 10, 0]
  - [35, 10, 2.459904736132516, 3.163085992503022, 0, 3500, 4, 3.3000000000000016, 10, 0]
  - [36, 10, 2.3659692698312726, 2.9523823171074284, 0, 3600, 6, 3.6000000000000014, 10, 0]
  - [37, 10, 3.331242593914242, 3.551461250951494, 0, 3700, 7, 3.9000000000000012, 10, 0]
  - [38, 10, 3.153980277886332, 3.4709733351757013, 0, 3800, 7, 4.200000000000001, 10, 0]
  - [39, 10, 3.4664580190007017, 3.5985588377009035, 0, 3900, 6, 4.500000000000001, 10, 0]
  - [40, 10, 3.1628894516187085, 3.3400472033307618, 0, 4000, 4, 4.200000000000001, 10, 0]
  - [41, 10, 3.179174846514339, 3.6989204214922062, 0, 4100, 4, 3.9000000000000012, 10, 0]
  - [42, 10, 3.081657205234657, 3.606544402134953, 0, 4200, 6, 4.200000000000001, 10, 0]
  - [43, 10, 3.538165141391839, 3.428782721482346, 0, 4300, 6, 4.500000000000001, 10, 0]
  - [44, 10, 2.9920465461901937, 3.546700368522212, 0, 4400, 4, 4.200000000000001, 10, 0]
  - [45, 10, 2.535187559318481, 3.178720033769015, 0, 4500, 5, 4.200000000000001, 10, 0]
  - [46, 10, 2.4780853503495117, 2.9658508977870826, 0, 4600, 5, 4.200000000000001, 10, 0]
  - [47, 10, 2.667075527510897, 2.9715313174177043, 0, 4700, 4, 3.9000000000000012, 10, 0]
  - [48, 10, 2.7506018525507745, 3.2252586211974514, 0, 4800, 4, 3.6000000000000014, 10, 0]
  - [49, 10, 3.330615729904845, 3.3990783140909397, 0, 4900, 6, 3.9000000000000012, 10, 0]
  - [50, 10, 3.110356140906879, 3.2649725114038857, 0, 5000, 5, 3.9000000000000012, 10, 0]
  - [51, 10, 3.179574607216679, 3.5073229069259546, 0, 5100, 4, 3.6000000000000014, 10, 0]
  - [52, 10, 2.870633356967628, 3.4223116603827375, 0, 5200, 7, 3.9000000000000012, 10, 0]
  - [53, 10, 3.1002350096195825, 3.634982534777868, 0, 5300, 3, 3.6000000000000014, 10, 0]
  - [54, 10, 2.673259640277992, 3.118092296021819, 0, 5400, 5, 3.6000000000000014, 10, 0]
  - [55, 10, 2.2437396525262354, 3.0880407160419123, 0, 5500, 3, 3.3000000000000016, 10, 0]
  - [56, 10, 2.2811133677944664, 2.9873752207887967, 0, 5600, 5, 3.3000000000000016, 10, 0]
  - [57, 10, 2.3535457897998575, 3.0193349019868587, 0, 5700, 6, 3.6000000000000014, 10, 0]
  - [58, 10, 2.8779743650964322, 3.260874621617711, 0, 5800, 8, 3.9000000000000012, 10, 0]
  - [59, 10, 3.136064282700748, 3.2548160919484324, 0, 5900, 8, 4.200000000000001, 10.01, 0.01]
  - [60, 10, 2.990083444777742, 3.005657596960006, 0, 6000, 6, 4.500000000000001, 10, 0]
  - [61, 10, 2.457269993041442, 2.8619315045499434, 0, 6100, 5, 4.500000000000001, 10, 0]
  - [62, 10, 2.65745582823624, 3.09200665455292, 0, 6200, 6, 4.800000000000001, 10, 0]
  - [63, 10, 3.0285115700347007, 3.2597657364881027, 0, 6300, 7, 5.1000000000000005, 10, 0]
  - [64, 10, 3.087042212242259, 3.65401944683465, 0, 6400, 6, 5.4, 10, 0]
  - [65, 10, 2.5957070907581596, 3.2524675498289293, 0, 6500, 5, 5.4, 10, 0]
  - [66, 10, 2.728258530084039, 3.1811720141059054, 0, 6600, 5, 5.4, 10, 0]
  - [67, 10, 3.6137018581906504, 3.487961910979296, 0, 6700, 6, 5.7, 10, 0]
  - [68, 10, 2.780948507684591, 3.1411307588341293, 0, 6800, 3, 5.4, 10.01, 0.01]
  - [69, 10, 2.5884554948381044, 2.898534526648439, 0, 6900, 5, 5.4, 10, 0]
  - [70, 10, 2.527079077364561, 2.840445924361321, 0, 7000, 3, 5.1000000000000005, 10, 0]
  - [71, 10, 2.589501513020922, 3.002247924148801, 0, 7100, 3, 4.800000000000001, 10, 0]
  - [72, 10, 2.178594744017746, 2.6438852181969845, 0, 7200, 4, 4.500000000000001, 10, 0]
  - [73, 10, 2.2581010900845535, 2.9607745782327, 0, 7300, 5, 4.500000000000001, 10, 0]
  - [74, 10, 2.757996633620422, 3.1738635376815116, 0, 7400, 5, 4.500000000000001, 10, 0]
  - [75, 10, 2.45054419317108, 2.957028012066935, 0, 7500, 6, 4.800000000000001, 10, 0]
  - [76, 10, 2.81576773531254, 3.212991595587674, 0, 7600, 4, 4.500000000000001, 10, 0]
  - [77, 10, 2.262244325352486, 2.759269585125996, 0, 7700, 6, 4.800000000000001, 10, 0]
  - [78, 10, 2.8373393451646507, 3.0353506254708096, 0, 7800, 5, 4.800000000000001, 10, 0]
  - [79, 10, 2.8464523076097534, 3.065046714015112, 0, 7900, 2, 4.500000000000001, 10, 0]
  - [80, 10, 2.794139444220984, 3.1013695178617433, 0, 8000, 3, 4.200000000000001, 10, 0]
  - [81, 10, 2.9308474304203798, 3.222843427763608, 0, 8100, 7, 4.500000000000001, 10, 0]
  - [82, 10, 3.1785658905859764, 3.3988145278855146, 0, 8200, 6, 4.800000000000001, 10, 0]
  - [83, 10, 2.555887606759212, 2.781520242433847, 0, 8300, 2, 4.500000000000001, 10, 0]
  - [84, 10, 3.0017395425729108, 3.099172523657201, 0, 8400, 6, 4.800000000000001, 10, 0]
  - [85, 10, 2.901189327485239, 3.0344824112696465, 0, 8500, 5, 4.800000000000001, 10, 0]
  - [86, 10, 2.227265686925204, 2.7685255849617696, 0, 8600, 7, 5.1000000000000005, 10, 0]
  - [87, 10, 2.5426914376156478, 2.868330202872552, 0, 8700, 4, 4.800000000000001, 10, 0]
  - [88, 10, 2.6642033212762444, 2.9282371585756874, 0, 8800, 7, 5.1000000000000005, 10, 0]
  - [89, 10, 2.672362542859602, 2.904773586398736, 0, 8900, 3, 4.800000000000001, 10, 0]
  - [90, 10, 2.6631004989158957, 3.034873758982993, 0, 9000, 6, 5.1000000000000005, 10, 0]
  - [91, 10, 2.3724442784998017, 2.523095095936503, 0, 9100, 6, 5.4, 10.01, 0.01]
  - [92, 10, 3.2671387002540486, 3.5070776603808658, 0, 9200, 4, 5.1000000000000005, 10, 0]
  - [93, 10, 2.7272347002554254, 3.1452376849700974, 0, 9300, 5, 5.1000000000000005, 10, 0]
  - [94, 10, 2.7773220573929867, 3.1889396172286517, 0, 9400, 6, 5.4, 10, 0]
  - [95, 10, 2.7366580534916847, 2.7615692721457124, 0, 9500, 6, 5.7, 10.01, 0.01]
  - [96, 10, 3.160999540744859, 3.334155344702923, 0, 9600, 5, 5.7, 10, 0]
  - [97, 10, 3.048381139729837, 3.296313726733585, 0, 9700, 5, 5.7, 10, 0]
  - [98, 10, 3.5569587415617274, 3.4575528362685493, 0, 9800, 2, 5.4, 10.01, 0.01]
  - [99, 10, 2.647082803112507, 2.994234144792116, 0, 9900, 4, 5.1000000000000005, 10, 0]
# checksum 3a89eaf6bc49f91f
