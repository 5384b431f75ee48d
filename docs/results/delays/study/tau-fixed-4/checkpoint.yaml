taugait_checkpoint: 1
generation: 17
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

rng: 10587077477422844195 4954265789183084130 18160573424391040856 12339100904421495973 5654631181798421296 12463887087189763203 13435014404814488594 14333312601145078476 2343426369217134475 6336611632577733872 1907568759041169930 1538205963559044556 5860027579504166105 18214110393416251383 6789055254652013978 4489691219505492024 15062533072365594368 17524005514766185131 5080770295609636546 12650139216396476724 9331012380232350578 10877025600668315231 72227510774086852 27382148124197551 1418494131206901520 8700207503308079571 16533463982858698098 13139929393691350471 2467652659426461869 12772210139001318756 15766464296162386783 3448337299413809048 2211857502215085482 1452484927867524336 7732422537938776358 12219169840964082699 4940643005077258729 6412534209076635037 7159535901295718862 10828372264744518815 15467507260930339717 15058522573020894146 5227884243138630311 11776736221198199785 11911773088762167120 1687360861569512235 7558253870378934717 18437873741710116027 13589791743625845875 11105919993463190820 11561183560194165818 15774316522574065961 7569676309895211602 5786079086761894335 3058036652188404623 11382684942133641781 7256512736209698800 13330649471143016053 10343064508077774464 15359946166490501781 17710549028878475626 5062851767337611733 8982512080184948427 7859185459642075861 7004002704587617638 5518353572628071377 4040479048739724139 14124093004951620018 14478948468866889005 17323386450564269956 13318389174171701188 4067854737761578349 5672980294676252377 12837985829993005080 7358217834246952591 12761799506885658738 13491354951555748398 10057322118256079312 971537413293476603 14584099423534782662 12977434428379064420 6799697342775881304 13746479843159222045 6529877320447762207 4525352088718992300 15705057608827780565 99647558288192344 6023579754455353088 13587314708152389923 7147560965488682482 6033120107478127919 2583069597947219075 3257173298242889107 3491455667181083300 17402004445341970730 15653174400153347201 14960242992892827958 2756694318406391291 10479091036825136580 17568706400115386670 16354731231669312596 5807348370431308150 8042249735213929633 2336519856157604418 13547125551830809150 10039206515280861143 12219542311901623473 12663895609176370954 12213806487640999541 4146272791380971499 16472235198116241024 11311086186823250230 2060258237358222129 11367786253890525061 7825664538081857852 17962427106101491312 15262402629480855730 14389887593915985999 12777925097067836413 7289623541165470667 2884762651099772827 15818103878299739687 2599273697046237861 5860125306851792628 6695734562601614705 8553985423817277618 17146622599176754250 17950337273912257873 4526014895687639998 3831406510966705368 17128861439071376474 11010166954343301960 107087130699816305 3584869849471282329 2962648368343207204 5636666982445739694 10110271421061934322 13945197374092480328 3531699914145423778 9817334600298081340 14377225792415762571 992759495841384581 16029617323618183655 13795290486189231308 10551593031329821047 13255996580589408297 10371048553120836002 12768690844471946593 9322596434241441173 6030162433934853171 12918614451234548188 5646863860761903942 12449697489385032193 14164170669807121239 3329250622877566404 11409771478087231775 12355683012013926400 9430302124034177774 2191797426103992259 1143655635628343090 8334077166470803681 17638055001659318246 7660837283000305107 8309590275330716957 14044276495729924678 2881157967779713088 11078375902294284531 7531956043485373679 15986918198808732958 15324165506548763088 7749728904356343987 6940084782310879787 2455487280893984508 10550194582009326205 5230020437480725405 8464234253134263198 10235752576373352154 1908469578766833784 18193018244641250517 5578593174815811045 7964124128909354319 4600772857765370861 6846095080569283 16853154325907710286 15315490147318764353 4575789402463439744 5852476779534489992 16087880156309865228 13397744406021868953 16656350837576617219 6200833258141530343 11791330867447846500 17007348090722566016 4340108982505633146 12522642051957376731 5785890188642592355 18187380211722262527 17841631190285791451 9760784782486269269 5309227315971544681 7621637635934881611 12810741700985395421 9245595687120942871 6510079491139669594 6683281725911069895 16941094892421812439 16179930444261556163 812321939855792638 2869143626082842601 4982914549465910005 15356205877252348888 101764416947128600 13723651677129394623 5156914592188598877 9988249640458491053 9175419230833896738 9388743114923426133 4589818672311479387 18236159978874046806 16890479851349998734 2199560413653822262 13975476606459790711 10970791930359218246 8611866194135069825 14748795121869226469 9440439803717286063 17734345283802840684 9440512812440944182 10431076258337125336 8846138855373447523 18209996159532658284 9292232235895493788 13944260565779112375 13112313290815226992 7422803414779030720 6102763222852713807 11692903337649832992 6166443459895091308 11171273503392199340 2883808928721540930 13050261441440772688 4799880674164918845 16802109026260776019 4607751437057968341 12073452282740576760 12289051897870756895 3679631033665951172 13534754021110330630 8714732193839585549 7829831301618221585 5796571951916520272 5233059027019570784 9670882218507766925 12976040091928799615 4105228301433928339 1547688203348881515 313138258984579472 1567550687767310555 6008937790119890334 4496270635782479583 12224295956651164398 4257615767501400943 7514814349951092560 12105641280232607239 16745433354740692998 8930400390664341316 3356893284545928813 1060331540286888911 6453721387599519355 14699090656366758756 6260454057320944487 3996364253337636856 8911809323607182521 3979461384077189823 12550143404330201135 17111384695669270076 14759870454923470803 17219806439049889516 10111444623591312750 9532131740115059664 11210586696977032464 11154181581716986400 17756511706951133959 9911281653365590714 4243839393785402661 11856315840707064196 6414475892588411691 4642925039067384494 8574741839747569765 11422867235066333948 16888107932731705433 3685678117432310921 2994836892881933653 6028130071039493139 2238450042127371138 8236178238045804958 10089534889031343928 17584647363950990665 18298867869177344483 17324361072506672876 12690105021134424988 9318018092641994510 12084359074272844641 4894447599764122206 11591927792745374152 2900952337597392167 6846456449671191957 7519368525002160207 15088046439126783525 8851912237584336588 10970826522256409844 7829751890136667239 23
next_genome_id: 1800
next_species_id: 34
threshold: 6
innovations:
  next_node: 9
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19]]
  splits: []
genomes:
  - id: 1700
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.211098228482083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9658156004788394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7558908656068162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5535540279256906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7294901709644871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5285251442293442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4912645451738222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.816626969086053, enabled: true}
  - id: 1701
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6687378962272583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6318681962427857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.560065100499775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10463923737973713, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8993339558226903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1702
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4173128379774145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0307999696564758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9703834650567276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1703
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4014778921437692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5309576544151253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.910445263019232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9818087797600566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3051889642299925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1862267202693721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04934388250290778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6656419163221349, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8021507525421472, enabled: true}
  - id: 1704
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3869872736057889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.799574290572616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8528131295211967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.259153454930986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.040668282649344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.718114462144527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13690498334751067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.722845507686757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5604440980989032, enabled: true}
  - id: 1705
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15595284713717938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1706
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4486663205415673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1634923349109232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3334421521386277, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2217355233002587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5972010374674833, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0299622318933859, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9607044918617644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4772701555090058, enabled: true}
  - id: 1707
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.61875294118315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2885304748212363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0035850872949998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.903272169002437, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7891309429989097, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5345841330282586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3650273377843387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1708
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6932846215899519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7071733357018594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8463412722693858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10957902154268306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5560728644317545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6700770026343197, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046395267375535676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1709
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32875055183298507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7834622822129345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8843476788131897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5341189139120497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9708795799871942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7401231469311207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39425640641362936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8525214557881899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07034495189069867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6753898789644129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.875953272756256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1710
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6184760884025293, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.344322738740689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04039575517745092, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4955521493991979, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.63914074588314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.063389672024604, enabled: true}
  - id: 1711
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3652449586845155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2003817763203235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7499515809839028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13955451767521454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7460504532275716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.683300371334885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1712
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34650619929094084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6494499125213966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9583406816299523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.004626744404638949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4648319173175788, enabled: true}
  - id: 1713
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13535392190707418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5336829993317094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.468663526233493, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9916507500801286, enabled: true}
  - id: 1714
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5044184537417995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7335001274265289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7806152037487428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3685020837807946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6484892482445261, enabled: true}
  - id: 1715
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.499508391967727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4337487967588046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.366525391661692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1716
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5854643810699246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.21762339508313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29762511771037237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2374600263417599, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8539821053243057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9259917278645298, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.103298394736419, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8848636143905118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1717
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49536024251747524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.259829778674465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0708167911963358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.548377814545097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22362816490015194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38624164603487976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6924504941602249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13545252376396516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1142677596042998, enabled: true}
  - id: 1718
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2675198752374468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03767107208401282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0381559630215664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9121175285298956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040082924395088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8464907857214, enabled: true}
  - id: 1719
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5530487770707355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8609826097460478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3231692901733547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26503196586801125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1720
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8389508141260047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.026173094768146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5142179816263495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8403870086975997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2408524832291024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4027552304593976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21900401499173922, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8064776477184457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4920487814147494, enabled: true}
  - id: 1721
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2045762345502604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2840921477447815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5994328605999972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0176676063863903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.226802426804962, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8848699907947436, enabled: true}
  - id: 1722
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.119011404288275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9638297395417118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1198140756712127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1296729108597994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7511230338895104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6697175352680822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.695879328994463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1723
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0808068524598795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.278386100877043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6019546317775295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.44473625273044515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1724
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.776185004591832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6668024487673041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9861990203501978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8264815235177632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1068760174944134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0597913127605492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.738702590095902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5349100039938595, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1725
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1502801457349876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29327385269766126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1296673067970744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12989390870368972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9592223229550585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1726
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.403268705101015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1804506293877957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9821648439385975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.001050625417037182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1764880607100291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28086653632796965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7547627308083301, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1727
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7465982272252436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6753818319624708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6516987280622515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2732498941422006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1728
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6250648918107504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8956300578161497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5714514284540476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8092824579946142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6574158379309631, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1729
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8690294083652845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3115128115341075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47324840325108536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5350289464410526, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1730
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05649984451298118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2291791158922705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3334373801498989, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32640481059557025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4214734855086212, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8749841572129202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1731
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598912708772193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9555746176816755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.512567309342866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.823919048504367, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9044496993861564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5168382614197486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4324365164274997, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5800009862218913, enabled: true}
  - id: 1732
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5703361410378183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3369921059187705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.030283183470831032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30493936781239694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.025148947114319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36509093919966146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1733
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.056428530208251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4313771081807597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6658114373299329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3259463655559719, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9435731689831084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9866081013352912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3940156112028597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2863883352242964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1734
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3619007389078933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2092357327500105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4303248855863382, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8695288792715477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0753224442328922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1735
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6214809707196238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5520932289012896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4232018972474143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27834951266369334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1670950616152713, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9040274014562308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.616251135910731, enabled: true}
  - id: 1736
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0284620573464633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4523911295654932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3403976642844393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9569851099666287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5954408716430282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8154151668658396, enabled: true}
  - id: 1737
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2028924886817607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8786570295985525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8018267695916055, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9639400803857066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9906424105374022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.202470963177542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42360252561180994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3109297778904176, enabled: true}
  - id: 1738
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9932454276191405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976299299391348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3324059704874842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09483646569209814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5668510899338979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11494126465147403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5078452205417406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
  - id: 1739
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3122065553707893, enabled: true}
  - id: 1740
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8100277660668467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4926209237766148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9065323959899212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07488587600933849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14706088430720193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3818791827811072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8757393319797524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3482752789076789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7826296712985803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4676899569655255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3544669894087371, enabled: true}
  - id: 1741
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6365306500854759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1002534354196967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3101824127764605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5349036247329482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07359259808278784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3818791827811072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.30193698130385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4827717374271994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4499831386605864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47988362014592223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6415643597303646, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3482752789076789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.592215294675138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4676899569655255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.400290536977983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0380841620567685, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.82020958284653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3544669894087371, enabled: true}
  - id: 1742
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2296241551908227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.571943096641224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6090605108703809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.187430918809224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3881250909330151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1677218724348903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7998540593946426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.336205904610599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2504209962262376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41755308151146175, enabled: true}
  - id: 1743
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4755916490850064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8762391897379427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3007839600373492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3216616608225775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.194378823886807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.30193698130385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5028925109234073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13397993749061082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4139389717693833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746327420775948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2552959962284433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5619388830341132, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0380841620567685, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.82020958284653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0479776701828516, enabled: true}
  - id: 1744
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3658074542663982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.194378823886807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.908175976121749, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.822973480320944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1332350644008491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5193558428685707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2552959962284433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2504209962262376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0848730383754526, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3122065553707893, enabled: true}
  - id: 1745
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3101824127764605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41647943563625933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.130177315142548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5750677498915586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.30193698130385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13397993749061082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2757381143676275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9190295339508514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5193558428685707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7826296712985803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4676899569655255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8998350490942757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2504209962262376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.44984803755215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0479776701828516, enabled: true}
  - id: 1746
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.753041514660955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.130177315142548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.194378823886807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7978218807603104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5632180393521089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.44984803755215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3122065553707893, enabled: true}
  - id: 1747
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22439395437937693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3101824127764605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7724379176934943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13397993749061082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2757381143676275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47384681615927365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0982544582442123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1785239782825583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3504009335203646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7380865208963752, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5329354720537591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3122065553707893, enabled: true}
  - id: 1748
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4278163655008952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5349036247329482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3216616608225775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3818791827811072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9071970385117246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20903859386027945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47384681615927365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8674139234999821, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8998350490942757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2953066611886003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3544669894087371, enabled: true}
  - id: 1749
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6365306500854759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4926209237766148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7242017938273841, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5349036247329482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3216616608225775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3818791827811072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29050686652564384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.30193698130385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4827717374271994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13397993749061082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2757381143676275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47384681615927365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3482752789076789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.840139158660872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4676899569655255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.206743975996349, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0380841620567685, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4762530910437144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07947987734715906, enabled: true}
  - id: 1750
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11498198016501648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3002306338806044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2945915118274256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9178957850492935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3688541700299122, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13344867075091738, enabled: true}
  - id: 1751
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10832012558169588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07372237867245013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3567553258809752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8743400923441226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6343231507754498, enabled: true}
  - id: 1752
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4729009612821523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4573802946232014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.020872441385380913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1448062317626979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07372237867245013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2956055922120595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6033437056782758, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9056678287400224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6343231507754498, enabled: true}
  - id: 1753
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2784018158321357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6586069918364221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10832012558169588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.119685442345573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07372237867245013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3567553258809752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8743400923441226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3546286940842063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6343231507754498, enabled: true}
  - id: 1754
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.616279576523226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6130383690710932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10832012558169588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.119685442345573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07372237867245013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8824011961678675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.754494609783416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2312929815937783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3573172212338789, enabled: true}
  - id: 1755
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6328091348842542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0414050501981147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5619836655964112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4853883836421156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4590945668875599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1026055136074717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49614186935831045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19774216907657638, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2477224592012006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9122193602770382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 1756
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.270863211160156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.616279576523226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8270697222144465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.053849736421676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38616312543681397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.119685442345573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6755879438585255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.253649964908223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3421206750116582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.704141113189448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.818739077089085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1757
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1771564884022854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.020724859823451, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1448062317626979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2871181112365182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48261289778621436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0164076295965936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13539099545505218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570766214496724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8424399698108815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2956055922120595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9413886636815687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9957900749052853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5128623705610087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47289085182543567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24820075429530497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9056678287400224, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2653074744169255, enabled: true}
  - id: 1758
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.553835359295889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9124364257799169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7831933625201228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0024168462624088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20095844026047466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9908694084800849, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5264769545921496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1759
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9862858332886826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28210596081077854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2675535128111828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.991869211732774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.100923708474785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7891468406226712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0471935113376063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7613221877938314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41187996457708875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29678413524983394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5872081461337625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7247424322819509, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4487234300820011, enabled: true}
  - id: 1760
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2843805015232443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0573603954416364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.598912580803721, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.052113242123446965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0914052479225376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5350178885554961, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.532199245781674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2290684371751941, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4360370705671155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1761
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40734344803507605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1696399448103407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.587119968834473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4317338138216607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7232989355997713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.546804829025398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0246230482537144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7533776777425895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2707483254896126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1164162409357275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9581733284563672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0481727540739807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1762
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17633551116181706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23000034837409988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8658391599329112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31808495430619055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1215120104346137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7609448502444189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5484358986705824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4268520920856698, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.28344590127961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27022486085611347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8402623947166692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19063958545667684, enabled: true}
  - id: 1763
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.029641589088773457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0573603954416364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8795622639326233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.052113242123446965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.022604331164955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.015535118216760999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8757958101344688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28261480893781177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4525856069751149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48894095246441505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1077490631803601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8165744647125264, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6070679570625468, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8085115614479829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6970485802413103, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7919953163222728, enabled: true}
  - id: 1764
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39653745151624437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8188700817832364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8124684056117953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5148854209211229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.470142604542502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8416940064194935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7471511851996901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.438746052257334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5129148944001621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3790108055747858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5390100152296434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5004213989692551, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9148729815599075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6027185289570862, enabled: true}
  - id: 1765
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5958239463602909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3208566020382781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7618964016932703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5644631373097133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13734152012605919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5967189949378211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.848499352718963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7919406889022713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9118341297874002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3301156739299416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7769931349530927, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06453555860237581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4120494395648867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2453926173217979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.011468012004644978, enabled: true}
  - id: 1766
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5958239463602909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2357201774795865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2828643594497322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5644631373097133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13734152012605919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5967189949378211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7773092484820068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7919406889022713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5288286321821591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6888452096264615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5195533457906054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8247610868941768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7640670946484533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5519842049523191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6010345841617453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4120494395648867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2453926173217979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.011468012004644978, enabled: true}
  - id: 1767
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8727075520606962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2357201774795865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9782116768087661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5644631373097133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13734152012605919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0861577741558048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7187106783532426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7773092484820068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7919406889022713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5195533457906054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09583652417377664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6010345841617453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4120494395648867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2453926173217979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.011468012004644978, enabled: true}
  - id: 1768
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8602877180174083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.931270964193256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2828643594497322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5644631373097133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13734152012605919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1210267253289445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5967189949378211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7773092484820068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7919406889022713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5195533457906054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.398816307630145, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6010345841617453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4120494395648867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3380307373328229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.011468012004644978, enabled: true}
  - id: 1769
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5958239463602909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2357201774795865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2828643594497322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.749983632808594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8003163629178685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2688404215145468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5967189949378211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7773092484820068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7919406889022713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.693854515153062, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3171444196877702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5195533457906054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8247610868941768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36175492440333235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6010345841617453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25607152737674654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2453926173217979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.011468012004644978, enabled: true}
  - id: 1770
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0037736812411122145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1312797146238582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0967482934184654, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5644631373097133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18229340552702408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.469303082032825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5967189949378211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7773092484820068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0009978902091757336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5195533457906054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8247610868941768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5445211839919928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6010345841617453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8133000745604613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2453926173217979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14671483982043898, enabled: true}
  - id: 1771
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5958239463602909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2357201774795865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2828643594497322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5644631373097133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13734152012605919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5967189949378211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7773092484820068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7919406889022713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5195533457906054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8247610868941768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6010345841617453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.031581248008473395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.484137478181535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48651530526566195, enabled: true}
  - id: 1772
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5990804471529132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5336368667969411, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9280725868308484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1773
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.063116921511487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28447729647845255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18270071569719598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.974582921257789, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8632060921206595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6149404011557263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5202388594624443, enabled: true}
  - id: 1774
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9603902142598828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09726732678018168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4979753634219136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.906879300992815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8099398865813202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.753272851411733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7301462520710245, enabled: true}
  - id: 1775
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5729579758024043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.077967176963743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.780895791722113, enabled: true}
  - id: 1776
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4491977485284101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42916745189317507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4021377490283902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0088846486251692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6739237654863834, enabled: true}
  - id: 1777
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5238315044055872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9999236512167382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3347254741410032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1778
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4142102999917643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29923061072094875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8715373434074758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38247054546960696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6889443893311846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0890284081940732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2047088238009707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.480688268769409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4692721490460366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1779
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2187381682396209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.798910322492455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44623498020479685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08104872228253357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1780
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4011028351782106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9140751829297955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23521247929860623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.792647709869589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9643118438135163, enabled: true}
  - id: 1781
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9553665433850482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487557988040125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1529891607906202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6096995967126344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1782
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1469910262141298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.028845160464791797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3464363715539396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.033406393225679, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07040252030838479, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1783
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2574106059961243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20056869852452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9070697846014508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2895078178387349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.523158524344389, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.133819181764181, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0817572292965105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1784
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7110919345898871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5254207461842233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6230767130066011, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01738076300499225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7697729003620162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8697581479907857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.204858328879484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1785
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7202306482262472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4843761800997315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8347098970648651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2581246171022635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8337357689489253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4982610880026268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1786
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6138002586990905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.463585730020098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7025177999081196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4031751758289506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9132645636861347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5863515508345195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1842676483961938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1787
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4392730230158107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.013035644125047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0391066561017768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6296809478543482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.246639007237215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5973497657046278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7489689811447493, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9866462845891784, enabled: true}
  - id: 1788
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1914317500372288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4774647192096513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.015090891550983143, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15612856775083173, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9744241414966137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3688602828674044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2798810337598536, enabled: true}
  - id: 1789
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4704745576164364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4255630614216366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0089080405535094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21422344258891113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6881910078971987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.695939211230124, enabled: true}
  - id: 1790
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1321160333870317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0482728057075454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34377556009046595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44403367062611276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411739192081436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02855365306130453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6262520556320539, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0539385869165185, enabled: true}
  - id: 1791
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6452534867313435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5621217176335553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6048681325410399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.7013072116766343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9820184202181843, enabled: true}
  - id: 1792
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32432333352310655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9799902453230609, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1150263065340504, enabled: true}
  - id: 1793
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8872447316762686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.973738581718182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5750529277715423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.178997022174453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009081877223828028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.37905523127903473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2711551176301164, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9101188037799046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1794
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0680729939815619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29159284280560394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08316044771876119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0758204405709897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5318438362507675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2378039424145313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0029561921340708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.523906620225301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1795
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6543767168876364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.735292607611608, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7506551506248513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9230404437750063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45025525425096113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1445644079905173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.217162585083079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1277761253988183, enabled: true}
  - id: 1796
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7588463915222485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2861699652141805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.126958836051913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17374383276821365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5777881750018312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3603906654855948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07472076989882734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32858631418110584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1797
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49877855461127374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28502147749397133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.413385490099987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2498417973928355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.008977259943309, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1646513109753973, enabled: true}
  - id: 1798
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24224227618146627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23505554616345964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6919685361984818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2079122915749647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22735438164820176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 1799
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4481569994350495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1038915671391396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7353716760350595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5021334833254658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3990592696050106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 11
    created: 0
    members: [1739]
    representative:
      id: 1601
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1673395812055947, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.751928368037023, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.05790702707739914, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.1481591386917716, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5568205132698888, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5793599440624756, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1988185465277712, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.8042235525414143, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8620057644032444, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.6629905326954626, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6193361307695364, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5195533457906054, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8973124517784338, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5761683078768922, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8857664681458977, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.30712421705194093, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5229018999446013, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.122056312736623, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9760331302814751, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.5497861633776364, enabled: true}
  - id: 13
    best_fitness: 6.065853825256406
    last_improved: 14
    created: 9
    members: [1740, 1741, 1749]
    representative:
      id: 1608
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0560372928157937, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0927084715210416, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9757627573452086, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5349036247329482, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3216616608225775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.07885163175417115, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7962162215206761, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.009454377115669987, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.007375538357784, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1544290741249048, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5012902093161682, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.033329015616911, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3482752789076789, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7826296712985803, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4676899569655255, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6013243501012625, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9831844559167283, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.0516807893469093, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0771892756272533, enabled: true}
  - id: 24
    best_fitness: 8.255921082093428
    last_improved: 16
    created: 13
    members: [1700, 1701, 1703, 1705, 1708, 1710, 1711, 1712, 1714, 1716, 1718, 1719, 1721, 1726, 1727, 1728, 1729, 1730, 1731, 1733, 1734, 1735, 1736, 1737, 1738, 1742, 1744, 1746, 1748, 1750, 1751, 1752, 1753, 1754, 1755, 1756, 1757, 1760, 1762, 1763, 1764, 1765, 1766, 1767, 1768, 1769, 1770, 1771]
    representative:
      id: 1638
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.459283403263867, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1452335411678733, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.984811177431209, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.06017119542955491, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.44518929800289664, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3266165389003026, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4019944025903914, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.035777873493051615, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7630430199872924, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3042449918639249, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6003595860988129, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0502470866153928, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7341456396724722, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6101274130521732, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4304575805003513, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8510558151732129, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2767163601420918, enabled: true}
  - id: 27
    best_fitness: 5.7156780375005045
    last_improved: 16
    created: 15
    members: [1758, 1759, 1761]
    representative:
      id: 1650
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1473453720695982, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.124823055405307, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8125985074634068, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6402952681507539, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.056029533337856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.32885290588568045, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5489394842696106, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3446698450274268, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4188252183534285, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.17569428422058186, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.179486225094125, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.3013924405763317, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.239888445794581, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.24188921137627206, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9645640442961299, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.49263422685589986, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.1257558676748367, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.30591238517818886, enabled: true}
  - id: 28
    best_fitness: 0
    last_improved: 16
    created: 16
    members: [1702, 1707, 1709, 1713, 1715, 1725, 1780, 1783, 1790, 1793]
    representative:
      id: 1602
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.510932596888609, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.030483499026271454, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.018018889729689458, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.638820695951907, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.05815339434188904, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9245174173835258, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.814191748902295, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9796019601322369, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8757326614458656, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.082306510373092, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.526882863174158, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1302758584209011, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.008839127589752804, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.805965468735177, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2659186660686761, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.2062051576335207, enabled: true}
  - id: 29
    best_fitness: 1.3653669461543019
    last_improved: 16
    created: 16
    members: [1704, 1706, 1722, 1723, 1776]
    representative:
      id: 1606
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5958239463602909, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.4414178539675975, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8269469917581066, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.21319051191136407, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.9675785137202606, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.48182983120618, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4330647589610728, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8553325179415529, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8924045607534536, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7858797421310345, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.40785757418289253, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6010345841617453, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.2289789005371334, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2453926173217979, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.854342853965981, enabled: true}
  - id: 30
    best_fitness: 2.5912436480803334
    last_improved: 16
    created: 16
    members: [1772, 1773, 1774, 1775, 1777, 1778, 1779, 1781, 1782, 1784, 1785, 1786, 1787, 1788, 1789, 1791, 1792, 1794, 1795, 1796, 1797, 1798, 1799]
    representative:
      id: 1604
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6334126816661075, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2984469609141733, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5775370877383545, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.3829435511285575, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.34393669433208135, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8473385521828005, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8250801640508689, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5376633452158772, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.42562199174484827, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5252729580120379, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7210570753508561, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.24400611373944614, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8234043535202751, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0622233524179703, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.67785085137058, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.3371450850123883, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8335331547486056, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.5644888539980206, enabled: true}
  - id: 31
    best_fitness: 0
    last_improved: 17
    created: 17
    members: [1717, 1720, 1724, 1732]
    representative:
      id: 1717
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.49536024251747524, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.259829778674465, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0708167911963358, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.548377814545097, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.22362816490015194, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.38624164603487976, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6924504941602249, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.13545252376396516, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1142677596042998, enabled: true}
  - id: 32
    best_fitness: 0
    last_improved: 17
    created: 17
    members: [1743]
    representative:
      id: 1743
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4755916490850064, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8762391897379427, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3007839600373492, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7781918833230586, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3216616608225775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.194378823886807, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.011039982444057905, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.30193698130385, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.5028925109234073, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.13397993749061082, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4139389717693833, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.746327420775948, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2552959962284433, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8076736727959074, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5619388830341132, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9632857667681078, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0380841620567685, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.82020958284653, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0479776701828516, enabled: true}
  - id: 33
    best_fitness: 0
    last_improved: 17
    created: 17
    members: [1745, 1747]
    representative:
      id: 1745
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5284146415426729, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9593880648817528, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3101824127764605, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.41647943563625933, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.130177315142548, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5750677498915586, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.04669187916793338, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.30193698130385, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9063233637850042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.13397993749061082, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2757381143676275, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9190295339508514, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5193558428685707, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7826296712985803, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4676899569655255, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8998350490942757, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2504209962262376, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.44984803755215, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0479776701828516, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1131
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
history:
  - [0, 0.996850722406957, 0.010061335194037332, 0.0991793282110583, 0, 68, 4, 6, 20, 0]
  - [1, 1.8294266266746098, 0.04322702659400829, 0.22661483062142143, 0, 190, 6, 6, 20, 0]
  - [2, 1.8294266266746098, 0.0371111718654863, 0.20118783112090322, 0, 200, 7, 6, 20, 0]
  - [3, 4.0558342455350385, 0.11530722404474775, 0.4910573658266737, 0, 345, 5, 6, 20, 0]
  - [4, 4.0558342455350385, 0.1306830205556791, 0.5444263399153102, 0, 400, 2, 6, 20, 0]
  - [5, 4.0558342455350385, 0.18645643192173034, 0.6983358598836676, 0, 500, 1, 6, 20, 0]
  - [6, 4.0558342455350385, 0.15733402962210244, 0.5730618123495654, 0, 600, 1, 6, 20, 0]
  - [7, 6.6680553132926415, 0.2821738966534279, 1.0487317239555516, 0, 777, 3, 6, 20, 0]
  - [8, 6.6680553132926415, 0.34523587153249935, 1.1064858597080438, 0, 800, 5, 6, 20, 0]
  - [9, 6.6680553132926415, 0.24400646225245354, 0.8857376804833382, 0, 900, 6, 6, 20, 0]
  - [10, 9.170720959545596, 0.4045776692745184, 1.342261714607672, 0, 1093, 12, 6, 20, 0]
  - [11, 10, 0.7684935253306533, 1.9543962664204018, 0, 1131, 7, 6, 20, 0]
  - [12, 10, 1.3607587320238226, 2.480550178894415, 0, 1200, 2, 6, 20, 0]
  - [13, 10, 1.2458788458332903, 2.475145461088435, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.6141857918686856, 1.7390413645643, 0, 1400, 5, 6, 20, 0]
  - [15, 10, 0.43740683566661254, 1.3694218608068545, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 0.8082634577596411, 1.7908956335744175, 0, 1600, 7, 6, 20, 0]
# checksum fnv1a64 d19176111b52a762
