taugait_checkpoint: 1
generation: 40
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

rng: 13458135015658628329 3847291973841121901 13735578666320025410 16156841373913600091 479043273893188811 15940093749174611871 15917378093751920793 13009409817307595852 16621727129724743280 8874506265531271903 11856588660917038699 17569707447900215201 13765736579565979971 3623904328014866535 443433880645838108 6526680553090027872 11039782398264802596 11508281515495726751 6973966541443945811 16269419796264625970 7592587324570002099 5081787098017421540 9124599691730765555 8273053146268676183 16153709439266210936 6982041533040013354 9847187381549724340 5158915971735701897 11420631283807304255 17561025767441191003 10103436838150433084 17077645567345161415 14682617636999251853 6145767836792399879 10208987910814725269 7289589698861307905 13437421225002014606 10128100326974726562 12507472954573459500 4241780352380747330 13708772676876309396 12365665289129752105 4370536076901149005 6547469205160652378 4162554340237214411 17915280801428892962 6213234855895727886 13836177998267948295 2246311416606868935 7007199967616550597 10090126128772124577 9743893796772186967 5249030649130052538 14251201877294849490 5258346330316901052 7297326499125256399 4664382349811311393 3748888848386725160 13854529182161252288 35626474135437849 15707569289643105590 952193598679324161 917018517018467522 14950982320554891285 1116175927393209973 15232606023402260523 8369798098423614880 3488036077250773552 7277352898951236350 6636578102437616845 17664452099448968396 6830664142240480415 3627188884471257402 15799838537709426452 18380566871186636914 8354292192841272011 1607034949816956006 2415026280781321591 8972800464771971520 13929967102932414385 15933267291424384392 5816474831025309381 16066021733167343435 16587724370931400383 8273545076076323979 5242559345244585283 11306550525829324765 16946157015326390741 12303147854482609762 11035855114720435129 13537328602419701288 2553937353301540858 12203562056971936123 5368032100267692691 15564282027208675385 12030479004114623250 6966168222167069281 11700300799956506009 11386772773459766417 13692980632126066631 15178799852806026422 6320427119722794560 3910748377713539500 13911933603687544555 4367286576066572479 10242001460267054937 469125587255523799 5121026796202049924 15736499260912190793 16725362706271686949 5968551144143998527 3916193715685196226 14301206060005094485 16255594566724454604 13089031025682856688 15836185035545284818 16245554406551561513 5722262656307674089 15041916762858418362 5283141621610284185 6498131696906469926 10948868702062735273 6210222561763611253 10046406504645795240 14094218766448113103 15319314271806353087 10806972054953209277 16178416005008359736 5963960389588874712 6261930842866608862 16955675922121384994 13266321416103171076 8582079154748817436 11834702693123079651 13601459827087833660 10934556871260032875 5781129401139436886 8163240375469904360 360454681158799814 14574729915820077005 1973752619142324748 4910186128498054746 16796123956571713493 15906719272875471217 875938999950326614 5922500674035500144 12136585660805580301 13204203923214295010 16725651665921573028 13701386811187061426 8842553224820797460 2874940352611356716 15179526281063578896 2335870902040928236 16111898893776180207 15007413252510550090 8449229082591028471 7023716955202164230 7664182355627027207 14101685708030608573 4229397110094354484 17247575206699040659 5408964975445890407 15283367040581157363 4134763940797096855 6996325061938137040 7558310024265887166 16092311165395416318 2820090505653637589 5567427032808469346 7033009154813843168 9909207573285251449 9947518702817926494 12373017794489004309 5222294235984454533 14035895902556689767 1562822657948647485 4594580343755714733 18258059416215028141 9464103747378634628 11722776355007203223 4586911699139938661 8619155233209961475 5303663839273619706 9839622086057221372 9842360699376148631 4369665207594243178 12899158159285823034 3048587783818934635 9978920090761950868 12449599926712252689 9777224903312325632 8812750347102574882 11371635069387614901 3816088547550648847 5488243559735640895 3420606021346500317 8060924309574049597 1242342778395297386 8042455029426638993 10502569891549266602 16468044254072691736 17537356034751105644 16513910892459215141 11669841584551432574 5450395207850876606 11693643505218172238 10167869171736430925 2003564573242732465 18232838726826777224 13277636072108985537 1292150518841903632 3955439519988801159 14173360750070628968 16271268397199481012 15773136389871923164 9035347841426631067 12816527230061669305 13747614405108986106 4766540378193355327 10653820348722472924 8809415034186642416 14185418316927144144 10754173913014937109 6226775564209937724 7094388509012023503 8095605380105611435 16769137777440750640 18288133115975018755 11897054475050256483 12229528689974027552 9495716333490005327 9700099120654713584 15963290413237652674 2661926576974756282 2796028762472472453 13855429953176720226 7137880790331012237 15916655149957413068 13719878168045345469 11039757592373122699 8734123182958989055 9955164720052547787 10887833788024307331 13258900007338047134 11598825662126132733 6302274538110302957 13347235943174119971 7560597430942069085 8524772965999403828 8653528818641325260 16709808585876395719 7579689818945193399 17647955561471717458 15186403332043399859 6196584693763421353 10819641918520763107 11535265528725114043 7770311109329724024 11034627524377539072 4340586723264676837 12419250033425348654 1867203552438391018 3967097120449109401 17177068631685881379 4710086550366799151 11029938592514350245 3759505347898138753 5443813298945936551 2673966863632409339 8681056411159683838 2263642868577263738 16073107712545402245 16487413036846161942 12152938103175462708 947680646458235076 14733068683613482823 9653754161213264842 4380844041943157244 3485240715588287355 4347145126014991903 16104479964426626736 13439062875874851123 1388450148161718392 1020682029443740128 1351578742818205196 1439968303217337642 3340905258902788569 6959697126682294904 2536315807462478322 12590325302086627681 1852656769447361955 4237307537539164235 12568534301896193585 4076314596705651746 11019369902638454530 13163709612749194830 14788063087222679950 7262104178447900507 10312356035909977830 15121671662703743874 887086048106493811 7802810887864151221 7725577877026248481 4683604611304448990 12430023299163491978 7051774315377453704 6546985183174493106 14936741825034558861 9922032814724110290 130364639478274227 1880011154970739671 175
next_genome_id: 4100
next_species_id: 53
threshold: 6
innovations:
  next_node: 11
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 5, 23]]
  splits: [[0, 5, 10], [1, 5, 9]]
genomes:
  - id: 4000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4228271169236981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2655433586822804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 4001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.199203281557428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3577149711823371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.68672993557588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4119930397796998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6635145967123997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.288120458965747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.180303725790836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5166649189751329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28490970958859063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5714749744258496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.871639870011399, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24478201214673737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27756953783321237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9448595355821983, enabled: true}
  - id: 4002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6128035790157873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8326062890672221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.544500366218432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.246487888367797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2655433586822804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3940841975184681, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17044270272224338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27756953783321237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 4003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6885511411364758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19447494167916735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8109430631291061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8326062890672221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5006273526560703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7704313216462716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2655433586822804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5166649189751329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4353210564895744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27823871671415323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4735563799439084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19527443240359343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8640777985754655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39529867653094186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27756953783321237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0230542166265848, enabled: true}
  - id: 4004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.36969090795141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8377857588516335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9905759566334706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6231300250061136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7387003345331047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7792232761756845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.180303725790836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23840041379435659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4583717662159738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283408614102174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6155633141710158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22964175654133567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04094165369910041, enabled: true}
  - id: 4005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8641334938324989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40816759470375774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8914699539837466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2655433586822804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.180303725790836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4685458812959127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27823871671415323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9389901672299652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 4006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5008480366427581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12466725596632244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.253976755224929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.68672993557588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7704313216462716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.203918459733194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.180303725790836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2272455483950966, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6959284376529715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1470873607818306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36626888199786956, enabled: true}
  - id: 4007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8098302262195058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1097547669157013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.517046264756725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.349555244020627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5006273526560703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7387003345331047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2655433586822804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7845241518161044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38557710880212237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34553848626504624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0016975325620536275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.283408614102174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5483837022696325, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7531600194673465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28932701561402163, enabled: true}
  - id: 4008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6251673175373632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5295862665344258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.703614183184152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 4009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6280841047439032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8460405808941027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7174118925565071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0302888056001374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.703614183184152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18529107724180383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 4010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12644870890262214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.557331165021762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.026972162162151, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1020240004092914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7548159441530413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6251673175373632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4583708850594574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7833577461972356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7046770851834565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.922598592353885, enabled: true}
  - id: 4011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7288386051998756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1444112085673792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2151118756439616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3705001301351651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2901543180464903, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5034198452534602, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0302888056001374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.993004485452969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6461081333152865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5454445106044051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8963256964716402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 4012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013200919671518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5755742887482111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42743872083882734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2151118756439616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7174118925565071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0302888056001374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8185982781770897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16154987626869494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.993004485452969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18529107724180383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8963256964716402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 4013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3404387726570974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01367574423391621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7560438889098586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44063260172425917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8319251673458687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8682572689806638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4583708850594574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7833577461972356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13130020997239739, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1438576847636455, enabled: true}
  - id: 4014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1885073268680924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01367574423391621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.667116691278512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0800754191438982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8045081028719652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1807467283584439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4583708850594574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.945810476495972, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1438576847636455, enabled: true}
  - id: 4015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2152866805291888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.62374395108171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28569226150574245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9306321848374248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0246891483119343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1807467283584439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5295862665344258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5547818064235469, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7833577461972356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3854786060763303, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 4016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44063260172425917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2151118756439616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8760700547856046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7751534912551998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.993004485452969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06817776720275212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.537595825783572, enabled: true}
  - id: 4017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01367574423391621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7560438889098586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9238831130308276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8716682330875929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4887561974156435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0246891483119343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1807467283584439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4583708850594574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.509126840236564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1010092697942393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2786881474077938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2469047827392647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.468609151887489, enabled: true}
  - id: 4018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32640761760336806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4887561974156435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349392206300404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6251673175373632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4583708850594574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18895748810141133, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2638428732559828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 4019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8298497629896787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01367574423391621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5877091777825707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.359206954939161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9161757163389623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8319251673458687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3953229540755527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9553649852804004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1807467283584439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4583708850594574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7833577461972356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.042697888554879326, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2786881474077938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4652585813152585, enabled: true}
  - id: 4020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7260438775717919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7560438889098586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.247638709689749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3307976549157914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9161757163389623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2151118756439616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4887561974156435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5274412918830691, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7174118925565071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4583708850594574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.993004485452969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10614021462094948, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25233598887060116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9353484577421951, enabled: true}
  - id: 4021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7089597466989801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7560438889098586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.123272498419342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21379229115604326, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3711891431718993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6341853457403531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5295862665344258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7833577461972356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2786881474077938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6860080764227803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 4022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0186775583155998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44063260172425917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09017146144179461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8682572689806638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7751534912551998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.703614183184152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11341001023990427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.537595825783572, enabled: true}
  - id: 4023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01367574423391621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44063260172425917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09017146144179461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1807467283584439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7114381544019364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9087691740120505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11341001023990427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2786881474077938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9886088126678606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1921653682319064, enabled: true}
  - id: 4024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0120673253030272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2151118756439616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5192376302102992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6251673175373632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5295862665344258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23666521590390063, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.703614183184152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9619833311278554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8963256964716402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 4025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3496239326115327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2508365028286919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.060841767671376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3652172718177908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44063260172425917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09017146144179461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8682572689806638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7751534912551998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.703614183184152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11341001023990427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.537595825783572, enabled: true}
  - id: 4026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3437942082375971, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44063260172425917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09017146144179461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.55799334662106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8682572689806638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7751534912551998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.010187967976806489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.703614183184152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09240811356530731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11341001023990427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5141754578147114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.537595825783572, enabled: true}
  - id: 4027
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5523767283970171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.635992354262533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6283816697623955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5675771955784883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7751534912551998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.688325229567792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.993004485452969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7143909318913635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07235841575492569, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8963256964716402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9305877651450825, enabled: true}
  - id: 4028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1263214144636021, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7560438889098586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9819020964447023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.504327890156526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8319251673458687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.191955263433456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0246891483119343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1807467283584439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4583708850594574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1032381138941933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7833577461972356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2800058701396575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8668885788838158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.363069078025668, enabled: true}
  - id: 4029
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2257463168523266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2151118756439616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7174118925565071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0302888056001374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.993004485452969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33411906987904727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18529107724180383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8963256964716402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 4030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2764020634651332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4227332802733361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2809959021301044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.433997762169342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6251673175373632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5295862665344258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8191043477403128, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5280411248314976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.369985292066684, enabled: true}
  - id: 4031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24214815328183514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4807075315542768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6882270258272545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.726501634117657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09627390142084491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2151118756439616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5900914238647312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4582894643428526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7174118925565071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0302888056001374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1346529773075662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.993004485452969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18529107724180383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.201127208264703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 4032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8231511548681825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3998388666146024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5419101149431282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006284925522774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8186576982668727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3289202546334216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1178449364487704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2628290237409021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.704019568557148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7071175324219984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7965382888815604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7381583167562329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.588344889935038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238126534932634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5419101149431282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006284925522774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.39266590937352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9759347510562795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7071175324219984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7965382888815604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7381583167562329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.587539127358935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238126534932634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1238974105551183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4425318641951745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6167053198774435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0078010324742883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8231511548681825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3998388666146024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5419101149431282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006284925522774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.381588161193715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9823478416015763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3289202546334216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1178449364487704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.426934434650205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5331476329523324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8086808989958132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7071175324219984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7965382888815604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7381583167562329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.588344889935038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238126534932634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9732987872753625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2035630468710663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4612729850797919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6167053198774435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1283337660816282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4055600442624632, enabled: true}
  - id: 4037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1692812903783023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0450574167710744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6550781016745504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6167053198774435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.301086831865565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12778057501002832, enabled: true}
  - id: 4038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238126534932634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2452253808056695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1985305370313744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4209233018831258, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6035761236162258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8728771383287128, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238126534932634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.583513553552305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6542734337047476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1420353992642323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6167053198774435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.305721040224797, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.071057787768948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238126534932634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5579420134355546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1299905459047147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3263323712615904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8734068762394553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6686592882488125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1327362689092544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5660015148789791, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1283337660816282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5419101149431282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4255200433995494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2006276567118939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6167053198774435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7965382888815604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7381583167562329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6614305988852957, enabled: true}
  - id: 4042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4626266986415648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.738744201240296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3998388666146024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8186576982668727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02996618375036325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2628290237409021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.260395918784825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.704019568557148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8477527283848278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1283337660816282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.588344889935038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.085131527310271, enabled: true}
  - id: 4043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5172624101736965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3998388666146024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5419101149431282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6686805741147593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8186576982668727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3289202546334216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1178449364487704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3714423073172035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13677126941839246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7071175324219984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.935461677310812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4029613053021444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.588344889935038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2357037482452914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.470085801535387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3998388666146024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5457879434445804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26062542075474004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.006284925522774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8186576982668727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3289202546334216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1178449364487704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2628290237409021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.704019568557148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7071175324219984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7965382888815604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7381583167562329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.588344889935038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2238126534932634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5362400354192234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26920926679535717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4133414807715994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7276912179334853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2664134819885757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7973967324165561, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1283337660816282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9602995590121046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0056615646100935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.061570382689774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2179064363222705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1807867766615538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7270801468965185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9391621736371087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08099789697384585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2980931916193355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6131541365571933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05414332105745945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4566823585488027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5672827216281513, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5789145918445555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09144865143742492, enabled: true}
  - id: 4047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.497297621832788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8231511548681825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3998388666146024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5419101149431282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35453580222397385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6785332731901161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8186576982668727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3289202546334216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1178449364487704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2628290237409021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6046572454384223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7071175324219984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.88242358155125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7381583167562329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.136861970324001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 4048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17158685440552945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7219516324505468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29870745502743545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0313780674367323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7792354010613975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33347036476804437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6210350308533488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4202021398026825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2045882060337375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5087481245242567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5049762131341582, enabled: true}
  - id: 4049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17158685440552945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7219516324505468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1968927526244326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6128048560113144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8738481177828171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6836750220648902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4349940976695159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10021048441253741, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3217652110431468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6105554255867297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6210350308533488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4202021398026825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9305694051172417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8019430067138045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11498531765546627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9491469648932938, enabled: true}
  - id: 4050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9348954860066176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17158685440552945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7219516324505468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19636425077097164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6606348830202546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4758633106808983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2817176620150548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7792354010613975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.38714949304686813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12961527574307066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.671751930717646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8052701287599744, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6418303771744804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.417631026821225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0523686061650914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.501651165844103, enabled: true}
  - id: 4051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9348954860066176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18852288264791672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.443528365853987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4049578559444429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6635290640243707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.904548148985223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7167651241520994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4758633106808983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2680680209835393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4349940976695159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.38714949304686813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12961527574307066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6482617509094901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9527735143151728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6418303771744804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.417631026821225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0522519372673467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005890603815872253, enabled: true}
  - id: 4052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.047130741156125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4183863747696764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.443528365853987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1968927526244326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9512269793941143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0434381305519895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1428693982002596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6836750220648902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7792354010613975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47807245500349915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6781648395141706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4202021398026825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2045882060337375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5087481245242567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6419329400543743, enabled: true}
  - id: 4053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.960406366586684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18852288264791672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.443528365853987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0615284860870155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0956825419426569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.904548148985223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28644204925665934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4758633106808983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.124613257866992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6211404996811856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33347036476804437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24667770423773203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6482617509094901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6210350308533488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4202021398026825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8414062167266518, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.009041328235695367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.202364372540101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005890603815872253, enabled: true}
  - id: 4054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9348954860066176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.504196671644809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.443528365853987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4049578559444429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.035077237247242404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6349853750977723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5332823102248383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.237432645166903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.877691056005703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4349940976695159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33347036476804437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.794286509336684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42752095994636696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5911175020052357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9305694051172417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7397386624180721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7053881695318718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5473571966025479, enabled: true}
  - id: 4055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0876504541189704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3953132353223574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.570592442750248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2743708348605822, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.202544137553575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5110405957080983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11807762467846228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17439979041551862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0067378992906524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1674040463195446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1366844454649525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9713487342053092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1086606183165495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.12270934200351, enabled: true}
  - id: 4058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2200384402885332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0067378992906524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.014243879946481686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5364189040196481, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11064662494295374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5926029837800277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4707897151920556, enabled: true}
  - id: 4059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0827036850220673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2326446844462647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6206851782277185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7943479784623856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.322570925043375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2200384402885332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0421892501581853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6371453584120212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31265729876246096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2928562172314773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8767623178433328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29563216213893995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.073898387550087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5647372338405118, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1389065006921238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.688761482757053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.804258270748326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4707897151920556, enabled: true}
  - id: 4062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9503634168704866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4630682055650786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8198171609437179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4302381037019631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.991392271588737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47533435888345904, enabled: true}
  - id: 4063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6088667350893191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8041993715908344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3644022397488236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1674040463195446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9341207204360288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.374523035413008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9713487342053092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11387061423773165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1086606183165495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22897525788422557, enabled: true}
  - id: 4064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2901496349696831, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3874333762144693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0085694766117144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7301235131863342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5427453147304011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8700848721389995, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.568139493715377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4362132222732478, enabled: true}
  - id: 4066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9072766174938772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3008326716535954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13315670752479702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41508866865196326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41663680202101533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9860392154847233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25348427211986674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4393992926039363, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9713487342053092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24848919667051453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8723421251193741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1674040463195446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4030315742812094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1170150536965246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1366844454649525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12884564728977344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.043137368392105746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1086606183165495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42831738691763777, enabled: true}
  - id: 4068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.96098050687287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.180593392529378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2200384402885332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7713913014925706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2918434894353433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05870510897756981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6295024451736032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9673752405648111, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5427453147304011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8484413726415246, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4707897151920556, enabled: true}
  - id: 4069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.294144229516716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2200384402885332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.540447857395805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1069342573216592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6295024451736032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26843661175365074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5427453147304011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7876960374350637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3366276363335529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4707897151920556, enabled: true}
  - id: 4070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2455117199019512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2200384402885332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.540447857395805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3196304526246048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6295024451736032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5427453147304011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6001055195617953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8371242828062252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4707897151920556, enabled: true}
  - id: 4071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4614204423526045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15007090322381683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.540447857395805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1674040463195446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6511533991210259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9713487342053092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21417676025105403, enabled: true}
  - id: 4072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2380078825650482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8025118814218728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0067378992906524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1674040463195446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.053162344413645424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5743287444405941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1366844454649525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9713487342053092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.160174101258435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29032394498079467, enabled: true}
  - id: 4073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.260933346864452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6879062589714074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20178996208474076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0067378992906524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3335880341383448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6061529691758888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9619879528732207, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1086606183165495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22897525788422557, enabled: true}
  - id: 4074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2455117199019512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2200384402885332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9283615338481859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6295024451736032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.019813538996649782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5427453147304011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4707897151920556, enabled: true}
  - id: 4075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3040973680278882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7352870862878227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1674040463195446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36661404968266426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14891727656607606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1920866173138156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1366844454649525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1086606183165495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22897525788422557, enabled: true}
  - id: 4076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.830098654038828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2515551088239973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.476982666472455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38876654146993905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2200384402885332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6295024451736032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17008681782680557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5427453147304011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7973580397381934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17788027118583816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1086606183165495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30245979881098456, enabled: true}
  - id: 4077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2455117199019512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6658510466426062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5222984325288235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0829714938089434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.604465230563467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0067378992906524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6295024451736032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5427453147304011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9713487342053092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4707897151920556, enabled: true}
  - id: 4078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1430745586082125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0818562223277235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2200384402885332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.540447857395805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6985699279696405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6295024451736032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03841091379264849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.906928203074429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4707897151920556, enabled: true}
  - id: 4079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14912157797663367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8890942690127615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43147193779294546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8629084456863255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0513475763113998, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.415503345159872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2105050056444715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3496953505598186, enabled: true}
  - id: 4080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3417880364976524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3931130371152942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004100226160933716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7569960129638957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7010100005245301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9310646075321561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15297760886052592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8320334685509235, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6328972322130118, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2868878430735391, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2006395347066183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5577020941592619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20882475471220394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3061159938532757, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.138399341583962, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7538464819598181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.530578687960864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1674040463195446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8573392135165494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6272157373845536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3586184980314979, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1366844454649525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9713487342053092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3422819898667353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22897525788422557, enabled: true}
  - id: 4084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2667401147630772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.625100454611212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6092373508747504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5927427983762781, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.104154272953557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9103315419022574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21242056830710593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6097094001756107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3792536796780595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9713487342053092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11449981398348402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1086606183165495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28630284834234443, enabled: true}
  - id: 4086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2455117199019512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6354247704961231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2200384402885332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.540447857395805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19498006995350387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6295024451736032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5427453147304011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45236870165403614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8020200952165084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6579716745256805, enabled: true}
  - id: 4087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6073365834137565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0067378992906524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21699516971634503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5094283707951178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5141410610759447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7012361562116873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9817932762396615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5068317787561141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6971382193932765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899276712337235, enabled: true}
  - id: 4088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2529367330517736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7817118425459508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8699925031877105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.023478382517146464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0067378992906524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1674040463195446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6717010331409501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7343811573481336, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9713487342053092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1284488449679326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890992782040092, enabled: true}
  - id: 4089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6251950604345223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2997683367987976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3646101759115532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5386163516285567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02869252241900838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6966775862872187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0884906727172449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3301474011499015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41729703418395614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21775726195785783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4530794468492316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8267467255475665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11521621418775108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7084716421143766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9755881976131247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17563758898887405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36394233763295153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1086606183165495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22897525788422557, enabled: true}
  - id: 4090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.209006494365857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8323066433608142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24678457794173975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7779671077104244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.134130284363164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7560329823129177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 4091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4270855827533127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5072370660942442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1190825214609001, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.022696517068313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5734570907708305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.49939780811855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2577861187531297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.859429056696333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23882337397383746, enabled: true}
  - id: 4092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6898305505529271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.40963864134155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.491703767582805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18673150420980328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24678457794173975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6236680615414993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13151916749325698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5323869037150388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 4093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4032158331226254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.124399445350501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.70171099903392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4710972563546905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9685590840824962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8018491301259949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8947755101109361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.49939780811855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.265665489432719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.08727652582911, enabled: true}
  - id: 4094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2877069499062543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0738929186865107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8912172873763327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34279311390597916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6458667584193808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.731112201191733, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.185594009891086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 4095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4032158331226254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15456658375003268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.70171099903392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0527514301096943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5824531906721061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.731112201191733, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.185594009891086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2100515387832154, enabled: true}
  - id: 4096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.273660072031616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.052920726189386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.121894975258963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2610955032414265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24678457794173975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7779671077104244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.955208508874412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7560329823129177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6815598506819309, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3050875600909322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3097900260999187, enabled: true}
  - id: 4097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5214810927565235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7254819522956626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0738929186865107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8912172873763327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03902502228514315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7816025966821968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2610955032414265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13601541462221922, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.955208508874412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910119250750549, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8446059130651333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6815598506819309, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6752920530748403, enabled: true}
  - id: 4098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7254819522956626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8899346677230136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8912172873763327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21399901904793245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6486864033016903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2610955032414265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2921070757501655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5498876125739272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4245640706360065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6815598506819309, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.012541875561827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.838533755670856, enabled: true}
  - id: 4099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6807192098877213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.524150888683159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7254819522956626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2173631542985275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.260437882653205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12126601698633621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03902502228514315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6486864033016903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2610955032414265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.014412798627018664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.955208508874412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1898647377241662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6815598506819309, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9468024300910611, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.838533755670856, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 25
    created: 0
    members: [4000, 4001, 4002, 4003, 4004, 4005, 4006, 4007, 4046, 4050]
    representative:
      id: 3911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6885511411364758, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8377857588516335, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9905759566334706, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9512718981505071, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.255112709063238, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7387003345331047, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.7792232761756845, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.180303725790836, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.23840041379435659, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.0016975325620536275, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.283408614102174, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.44946619902546003, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3321614117262515, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7925955559325667, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7531600194673465, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.28932701561402163, enabled: true}
  - id: 1
    best_fitness: 10
    last_improved: 26
    created: 0
    members: [4008, 4009, 4010, 4011, 4012, 4013, 4014, 4015, 4016, 4017, 4018, 4019, 4021, 4022, 4023, 4024, 4025, 4026, 4027, 4028, 4029, 4030, 4031]
    representative:
      id: 3922
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3311627016417864, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5761084975811824, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.8347751653296283, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0052542088148788, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8867493904093575, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.558981614273288, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2885679585521062, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4887561974156435, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7131114991911995, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1807467283584439, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.9048164243547683, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.009480571140365546, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.208377770706813, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8732064641304143, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.615330902472904, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.068694483841367, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6534840474936368, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.5600800558316053, enabled: true}
  - id: 43
    best_fitness: 8.2864709553187
    last_improved: 33
    created: 33
    members: [4032, 4033, 4035, 4041, 4042, 4043, 4044, 4047]
    representative:
      id: 3937
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7506399549381448, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8231511548681825, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3998388666146024, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5419101149431282, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3104396296290804, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.006284925522774, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.8186576982668727, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.3289202546334216, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1178449364487704, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.2628290237409021, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.482137555535402, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.704019568557148, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7071175324219984, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.7965382888815604, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7381583167562329, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.588344889935038, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.778025322872269, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.153269363123391, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4400910171667876, enabled: true}
  - id: 44
    best_fitness: 7.334650825522397
    last_improved: 37
    created: 33
    members: [4048, 4049, 4051, 4052, 4053, 4054]
    representative:
      id: 3956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.3060972055120965, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.13602528455860874, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.473823417794764, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0754445844572087, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6690414707442043, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.904548148985223, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.21321427851966135, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.262721310403499, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.8612032313192453, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7954297483396217, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4066040866516953, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2872152768020078, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6482617509094901, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5086538303122046, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8836195763611991, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8507127114266337, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.27754622578897703, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2295812339254488, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1919307462610236, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.04215252965876529, enabled: true}
  - id: 48
    best_fitness: 10
    last_improved: 37
    created: 37
    members: [4055, 4056, 4057, 4058, 4059, 4060, 4061, 4062, 4063, 4064, 4065, 4066, 4067, 4068, 4069, 4070, 4071, 4072, 4073, 4074, 4075, 4076, 4077, 4078, 4079, 4080, 4081, 4082, 4083, 4084, 4085, 4086, 4087, 4088, 4089]
    representative:
      id: 3962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.729062275782304, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5089992971931439, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9943484283704143, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5656507136347072, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3386025880823055, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1745407780902371, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2529633476714445, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5658634542414247, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5828883110322431, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9039486038040826, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.11529556456421401, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7484336705932382, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.26193449495754084, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.7781514383465034, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.460232717973718, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.200316691343353, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.25072680278599485, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0871432597840558, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.13480159392963903, enabled: true}
  - id: 49
    best_fitness: 1.252909058866712e-14
    last_improved: 38
    created: 38
    members: [4034, 4036, 4037, 4038, 4039, 4040, 4045]
    representative:
      id: 3943
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0692731373917832, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8360841768044995, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5290904406756356, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9505621605059384, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5478596784062251, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.300600418790492, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3152228335800098, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6777618130938129, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.963424528881673, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3243627951144, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7717653175839536, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5429628914914464, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7183036955858335, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.818266975205042, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.752563916931321, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1283337660816282, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.1775530540997017, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.479266262034216, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.26732066144374156, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9599292838696989, enabled: true}
  - id: 51
    best_fitness: 5.292984667297951
    last_improved: 38
    created: 38
    members: [4090, 4091, 4092, 4093, 4094, 4095, 4096, 4097, 4098, 4099]
    representative:
      id: 3983
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4704035477640836, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6968624395847304, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.45467465975584465, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.36052109570927826, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2220322729363864, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.8201036763514633, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7475092840920123, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9696460672474411, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.11005980267240112, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5445468925935251, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19281770853297103, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6653311681540025, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9815631371896829, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.9628518309494094, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0145495893272765, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.10151001628924, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.06543733469336599, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.513946591413249, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.2156551317685604, enabled: true}
  - id: 52
    best_fitness: 0
    last_improved: 40
    created: 40
    members: [4020]
    representative:
      id: 4020
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9861194381471796, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7260438775717919, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7560438889098586, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.247638709689749, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.3307976549157914, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.44183050575492533, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9161757163389623, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2151118756439616, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4887561974156435, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5274412918830691, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7174118925565071, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4583708850594574, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3770044233162694, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2674893665148901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.993004485452969, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2117221169145933, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4075332466025998, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.10614021462094948, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.25233598887060116, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9353484577421951, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1370
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9988441295338903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4178687716369005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6526046012297673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0888709061827186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05926719776917236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2957373547873511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14828058876823796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29501676178014913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8168570538202993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5591560069243806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9538617315619322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41563148615589984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.369380384564632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.392942430875779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1020059246482181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23049316042119627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7651019166430835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2897383532469875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6267202776920853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4907327705071943, enabled: true}
history:
  - [0, 0.9550436630060014, 0.027169470649466322, 0.1344560688573695, 0, 61, 3, 6, 20, 0]
  - [1, 2.4332776570535444, 0.04212969266989451, 0.26469682969592606, 0, 113, 5, 6, 20, 0]
  - [2, 2.4432119412436633, 0.060968739699438876, 0.34882252374363826, 0, 244, 6, 6, 20, 0]
  - [3, 2.4432119412436633, 0.09018261962996464, 0.36960045803228525, 0, 300, 11, 6, 20, 0]
  - [4, 8.677460629166427, 0.8122109165327669, 1.7107210398484411, 0, 430, 8, 6, 20, 0]
  - [5, 8.677460629166427, 0.4872922349327351, 1.4115469327696768, 0, 500, 5, 6, 20, 0]
  - [6, 8.677460629166427, 0.634621696495123, 1.5114966543538992, 0, 600, 3, 6, 20, 0]
  - [7, 8.677460629166427, 0.5371634099364155, 1.3982735644439555, 0, 700, 4, 6, 20.01, 0.01]
  - [8, 8.677460629166427, 0.9080670456078817, 1.7049283143711895, 0, 800, 3, 6, 20, 0]
  - [9, 8.677460629166427, 0.8976699671691121, 1.7848598220425407, 0, 900, 3, 6, 20, 0]
  - [10, 8.677460629166427, 0.5958048170602628, 1.5108104142118952, 0, 1000, 4, 6, 20, 0]
  - [11, 9.579316562654386, 0.9053121439763941, 1.9921035864390002, 0, 1111, 3, 6, 20, 0]
  - [12, 9.579316562654386, 0.784304089563999, 1.8635150309145831, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 0.8198012213707448, 1.9224821223408997, 0, 1370, 4, 6, 20, 0]
  - [14, 10, 0.9157996550256349, 2.071353871865059, 0, 1463, 5, 6, 20, 0]
  - [15, 10, 0.7199522396946979, 1.7195135505896098, 0, 1551, 7, 6, 20, 0]
  - [16, 10, 1.14678570114265, 2.171159372006607, 0, 1635, 7, 6, 20, 0]
  - [17, 10, 1.3035884979276313, 2.6101551258077906, 0, 1732, 7, 6, 20.01, 0.01]
  - [18, 10, 1.3913903052136283, 2.873918921199379, 0, 1830, 7, 6, 20, 0]
  - [19, 10, 1.2814172124813288, 2.4135173715722846, 0, 1957, 5, 6, 20, 0]
  - [20, 10, 1.3747576551102991, 2.522257652521225, 0, 2055, 7, 6, 20, 0]
  - [21, 10, 1.4552549021093037, 2.700683865477598, 0, 2143, 6, 6, 20, 0]
  - [22, 10, 1.2665140643327346, 2.367769724563019, 0, 2242, 7, 6, 20, 0]
  - [23, 10, 1.295463409837158, 2.8105520231869168, 0, 2348, 6, 6, 20, 0]
  - [24, 10, 1.3116759780179186, 2.697466256917058, 0, 2442, 7, 6, 20, 0]
  - [25, 10, 1.229167146902137, 2.4942257998818214, 0, 2512, 5, 6, 20, 0]
  - [26, 10, 1.5816635809674326, 2.859581481553273, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 1.322002869365344, 2.7302705097084585, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.1394171573126763, 2.690171022957694, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 1.435497011026925, 3.012880791809288, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.7878082685351904, 2.8440453805650736, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.8650007430218718, 3.076388208232624, 0, 3100, 3, 6, 20, 0]
  - [32, 10, 1.315017039984763, 2.8353043667498516, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 1.6821823813332029, 2.833228128175129, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 1.7272757333688926, 2.8520204076625535, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 1.4216581808124191, 2.409362533673857, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.5417529101411451, 2.491241881103302, 0, 3600, 4, 6, 20, 0]
  - [37, 10, 1.0088534470908601, 2.0437063623535274, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.3985148933429121, 2.5168527148476096, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 1.5401000146243797, 2.6509461215450916, 0, 3900, 7, 6, 20, 0]
# checksum fnv1a64 610913ef5257eef9
