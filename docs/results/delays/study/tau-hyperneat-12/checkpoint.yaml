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

rng: 884977036443817414 16396804860018251191 958842527525522432 13258149350209773768 17502001618057905902 5542675307881244588 6232846153010509489 16298452388526321844 1386073120658984271 1642761888204324453 10793735354380883272 12789370400853005832 5584792513247763567 7411356928562008784 13222721431665601594 5243578217035120958 13275829070680719382 15662876240764178654 11393658321638790421 4286046138436639939 2508529396726742373 6948088964370776615 4028958355545254684 15157979723413345269 15096997279740172537 15354040654476398817 17326598086124933475 14089655869187755775 11436382561543200917 11880587433824482613 386031355649994184 14934019352942695882 16777785349124348624 4732275429635272651 11364546885033270220 2837197595355594498 5584401647280324032 10145418557960136681 5993465789220548946 7752762835238435734 14108526611849683406 7598317876001690461 17878007630619790628 14348708154308023133 17676135021682876209 4459124781606343026 432530761998287255 195453726436558021 5449666669255601804 15865538346273649565 10328820083977135784 2798942115725507782 2186058075499295162 3820203493713684301 776397178632624366 15548939408357322643 9565632058268596353 16512947364659748344 3266657971255882335 18432789993685826838 2448922636997917062 16153164115505653285 11289361684786563425 16431971994935753264 9917324452094675718 9603482914659906615 14144251491962575999 4588812516076295121 10263173861671126910 8764542737551287574 1142583213567849215 6682660964831003614 18147743494894274590 11925277601754081347 18218287688849740171 17685395134839164916 8359610312880177434 15331209769369667501 10869758105781352193 4138961215859360391 17755136499691986209 10734520108511510803 15415365242321081103 9759658240176677644 7199030132266397370 2159585294879375765 8600919517850038424 11483616907880107610 301081328997868267 5258595184146078636 12598879747798987444 8320567235467473348 12345529447332617676 10910072310849879699 30628214171322891 9473907291839756469 711314998854634986 17947589700584228436 1207889908140710870 4501061992173496989 1523625267391092169 7894953049076882127 16508592773960563563 2337408895148511915 16322640571243751840 2249489278038342215 12107608864206842532 2130288244961937302 17761528632020372416 2243928190215864280 6135775128756536562 12273867601214977229 12701763128674046191 3413899586864315739 12742529585147786417 1907932100665607862 1950153707855181713 2613805044256871493 7183761462073382748 3677491033965648828 3481621758179984217 13678909785135997163 16197550929919927209 1803980958118418559 11331284288743767243 16646394955455983615 8983271249856141579 2747622870188166821 4269647382100710122 4947792952580365053 9880636859685015604 11691718087427660757 10421752149564879739 2143795050726906946 16896230242616842826 6438345618987299646 8837970734653740785 3800073602922017527 13870953126222641116 4820533874629348806 10288379288964928024 10143366344877090541 11572200807988940181 6581206276403407319 5945407871415879932 17782576725924208963 6669968061912702594 6261473523561552723 12535011784406692764 7123044703770935663 12468421349504712357 14179641939817378941 7174222470212980859 4236056181382311384 13776293925305151615 17602150667468199120 10240918455412527096 12763039575500243873 5344087160005362032 1144696879979340297 10775699694095412599 14285220860227168000 16932452942787760222 3196497956595736806 4037620356752908122 3209696783267102706 2272014961286446925 2620250614934458131 14512726816518091111 9386532328552054186 7172596007631550393 4903558611517272192 4858090134531763115 4837292312336622726 11549345973606349753 1190787685336227178 2671460938345652542 10305610879331684020 297839250935882466 4843840624781212544 5993277505794701981 4128408893901471100 5875549935097171025 7474282869697001323 17689726462026827604 15109933858003755465 9078042980974835083 14557890609542161525 9154162806226348137 3112649059115392574 8730943720772062899 2813727825654035970 12761131290863441530 4089815307696470296 17926891210889265358 4918096396238097475 16257970855055924880 12199119500975674828 143766594673658339 11782425639024538152 18272546944649333850 12337103847213236932 14405205188439903311 17518775711909357813 2952357737341659800 12956635418327656020 6882833577949440676 8551243808519059596 18291278799817635215 17995878018775159307 12862086313011175850 2908238229907005142 1752329690787275266 12483797267638359989 888249463357549789 8205664447281081313 248002348726407453 10291749189083006859 8953685844260096785 11988948935572266038 11363322199847617652 13847211601466806060 14626371056575936708 17868932213166931357 12981971126383635156 17396964327497386214 266760183142654330 7653077192967720344 12132810692664089947 3807389594209356293 11550653033286555273 3866360773290200660 9676480430744360250 197888777598995418 6742324691963344540 17859143176367599188 1239150245119081969 11876954381079422080 8439915859079938314 13542982979873997526 1590879088800615457 1654518462716520800 7014193630051534108 14921143185065096616 7843313173206749443 41513224884908236 10363419131558187128 7568076669955738587 17601450867530282516 9426531017128664953 3949214500349401902 8561282766989876350 16426335963972410018 6392161117010241686 2395263453559250393 10540420299051615025 16410981610866361908 12507686611499375229 8303711234853214943 2719992404150962220 10897097017866201695 5655705104161161479 5233912208181108731 8544266185368294223 16102525484471986391 1296149445700737741 12114260789491332932 18375451344715020666 5528834148994958931 14070474298582256475 9345686860829132229 12690969218201562661 11364057692671270675 13957371915284040146 3472445077858807884 10564177003833579922 11346935427272750207 9314763088329685611 8702751139501821013 16581789874506798486 11206188775158722179 7187102887762000953 10757098453589647332 1041134097540112040 15503021905553986592 2882791335830147365 5807386647780461096 756115174581122809 2413475816654885343 457031726192349557 17730184036261916814 8020919717901658240 8537146373137573414 6843247485356730608 862408162781489540 12417403373553377643 8593087749353720101 4840598077826416329 10537804961374779015 16040134707156643684 4951194264827782659 1005721771358349875 5111077391074561515 7207524793396862422 16130752310712926484 5569959400674321381 5670742335269338269 5863377038915159182 1546291794691656658 15106589755370891014 11238014362875731195 10321054870116146739 149
next_genome_id: 10100
next_species_id: 162
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 14, 30], [9, 7, 21], [10, 7, 23], [11, 8, 25], [12, 6, 27], [13, 7, 29], [14, 6, 31]]
  splits: [[1, 7, 10], [1, 8, 11], [2, 7, 13], [3, 6, 12], [3, 7, 9], [4, 6, 14]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.185282484136452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.855376220049793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3106293879282411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29277750037440836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0478145781484758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05193727245140933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6873449495055195, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7508956271900653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7581388720327866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.404523896466876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9105578012526696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0301901707934622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.555334752256112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6631396686466586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9792268020971004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6543710458897497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3324148829149623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3884583649873736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.482610331705156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1087474776677466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7812011896056488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4940583101518007, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4091277370647824, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18774650506496426, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8728040476588814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7463245414205211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.200635148158003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9105578012526696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.731643040329164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.555334752256112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8448970802160558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1379664760290487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19076041022370793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.080241366217846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8930792528391742, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44543612861596316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2935936951440683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7189543806905702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4809551211731476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4042660772666058, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17218799496246412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.813052773654532, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9134540024328889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6415727944414062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.236864081920541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9105578012526696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1178205339695815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7811630157532172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9792268020971004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39173092423772227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9580763967108271, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5754442486362242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9103617830899257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7196246535271641, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5828658608412158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.04102108492905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1038645551345807, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8728040476588814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.404523896466876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9105578012526696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.555334752256112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6631396686466586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9792268020971004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3965563252159733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8930792528391742, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44543612861596316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4745382843654922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9522372094073877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8731745526312866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4091277370647824, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1682831020084254, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6306798242569936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.236864081920541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09631167598768581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6862161559921567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7876815883760373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3662231339683738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34829239992199035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.704609968957864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.04102108492905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5994771723818313, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4506333185838711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.185282484136452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7930471351047226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20268221934198571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7811630157532172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3106293879282411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10644701229114956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34829239992199035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7885743434703893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.487980737069572, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18592054065516017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7196246535271641, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.04102108492905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6873449495055195, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8177914328595468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7463245414205211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.185282484136452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0906334636678565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.855376220049793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5219176144461511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5076739233375818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12022622641241787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29277750037440836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7641572240139474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2596562925615654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.041774166619975794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4809551211731476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21769796467575214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19567822586181383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6873449495055195, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6754538980892607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2240428868161306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3383429001435712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0065830261079585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0906334636678565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.731643040329164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.037797025932091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4290399591020927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7281523574981779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19076041022370793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.800059766581323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04611724761143754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3453088472398692, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2935936951440683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0793906078205384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3759741323458526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4809551211731476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0146620153316937, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17218799496246412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6069282450789624, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8728040476588814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.404523896466876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734105284151775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.851658914894511, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1016642869070412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9792268020971004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48259832298885896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3662231339683738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34829239992199035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44543612861596316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6542427104367956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.995697102846536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5826004915739578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3857315278278109, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1682831020084254, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9285220382843385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8728040476588814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6415727944414062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.404523896466876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9105578012526696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20268221934198571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7430593829133473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5145866838868223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16521265465927515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8930792528391742, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44543612861596316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9103617830899257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7196246535271641, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5828658608412158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.04102108492905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9001930476373503, enabled: true}
  - id: 10011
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10012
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.681731871490078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7300115713644364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.791617249475704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37885741773890247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6056758780804201, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10013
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24262634630656243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30867655123243565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2917501922624044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2953180141160825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0372574581791294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5655270094801947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094603495712418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10014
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12174168796815088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5319423537389558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9236090626754963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0168484017780206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894611629451898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5494283463895273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7265365991736278, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094603495712418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10015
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17854814806983998, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.133064957586795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6879626791504205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5315469971850924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.371154489897913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.791617249475704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7207580097392086, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5390877975265316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10016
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2644507137180915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6001810897220565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7769962830206916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8025440998214285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8255228091973159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8634033111175972, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21815079664103246, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3954253793575342, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.872819422486729, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1552533805282349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.708958969142032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9337562913063285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7708143215164193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5264698780769692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3711761420094364, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5201675232755578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8579164322150694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7030685537987984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9411758152986958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094603495712418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10018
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5055963446917735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8450710874944048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9734329410127374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.791617249475704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.016197460444113868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.037741799797929, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6538767196617591, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2880799779338783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4032799796863351, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3858171094257823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07258999096879318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6365382287657964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1046212235216313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10020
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.597917060090821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7769962830206916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3379613775046366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4357421139037747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2206542112369636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0716122501006265, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7108463414428783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7289522591338944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094603495712418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10021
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.666127209234239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.061463149616727386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5725335087736318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.791617249475704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0526500123598892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33940665976118767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04123639166424409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.4894227502089565, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.050226496814274366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5382530675421915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7769962830206916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0031380646880344587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7211865060778483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.961524011429782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2206542112369636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5771212589864543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9191016737955597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.896074377416945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0886352583140335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.586766211610203, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6536532318964933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9777980764470771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7425055180740585, enabled: true}
  - id: 10023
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41589236305386973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1769004583184366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7905718255106438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12079560726677888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.516583136168478, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.822041570407394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.164213004136138, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1304229694439598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10024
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19170827411618788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9736183937754995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.697959023560622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37885741773890247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1577234444633948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08643917200853868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.970933751562587, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14370103491574338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7860400630012435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8203877145350809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3113921131047249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7030685537987984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26466859753421756, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2090210590529923, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.465902340630894, enabled: true}
  - id: 10026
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4046659139441354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6042269259229232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.921478264658425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2206542112369636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0052957065521868, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7301213121949147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7030685537987984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.378917921321053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6536532318964933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094603495712418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4418672742536821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.514897533030674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5241651054485967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731001775529818, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37885741773890247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.756514752603374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4379415397586657, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12652266686467417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10028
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.359741576369188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2329393235614288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9333404482434721, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1071874806915929, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7211865060778483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4357421139037747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2206542112369636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5735969994911849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28217553712108134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7030685537987984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3903148221762488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6309707024817116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10029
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.894826050931869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7449551554556646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5319423537389558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2205053108097241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.039225425915174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.294137690304297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7030685537987984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6938352730134683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.827111338996025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10030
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23979170058996435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7099403711266028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5824995688880177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.852851521823443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34706181659493895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4879772022053419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3274114242268875, enabled: true}
  - id: 10031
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6168057342597987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.027048556163738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.212499655923887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23607561600511773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4257776225354508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.791617249475704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37885741773890247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.80277041673958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7333647548139259, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10032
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46833448483867635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8798744902954301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33459941207989097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.831290387324971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607041975309134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7040061300001175, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.670414273361707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0006257674377625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7282863529650441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7769962830206916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5784819147925617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8503295619235195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6037649387189332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6280205584399338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11352753085672074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1061091316486444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.382474187123378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6536532318964933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8025550037101772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.791617249475704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6957110771311455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2427473027154181, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7686589908749775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.288819133418731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38298184230931454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6234186392583649, enabled: true}
  - id: 10035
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2952563709324623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.020501199895088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.968720468890154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6374283828628433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9316030109510895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22330904887431413, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7189416750970798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10036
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5319423537389558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4357421139037747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4467724038400926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3439469510475943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.341967212122777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6536532318964933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10037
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22088799020514038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.795758122294642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08650140810939883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042593433298318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2040771178210632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10038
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7807596145034386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3798753519770683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8318809853644966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5319423537389558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.241982712865087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37885741773890247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6390093981528161, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1075853656966195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10039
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1970451866058841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.791617249475704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37885741773890247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9945447527387069, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5896434805815387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27128652885418336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6647097726865856, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1923290290897746, enabled: true}
  - id: 10040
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41079269927967543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7217036782422546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10058796470096418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2770536580480316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4811295514697963, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.21503721116921, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.031545611486984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6206351132093356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.446797926712532, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3949671637692584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.217970745134558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5319423537389558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1271354394456656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3450675853583363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9925869368257864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3873947070920525, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8283500775241532, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7030685537987984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.093516959650274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4016756108135784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22983845099754077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.5109708057537645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.212314925052128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0393374596996066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6536532318964933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6028565248742871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10043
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5802405454580828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3058411812680035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5319423537389558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7629032120819579, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4357421139037747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2206542112369636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4047902478526487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7030685537987984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6536532318964933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094603495712418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.374782687878532, enabled: true}
  - id: 10044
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2765563744325259, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07307929885738687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37885741773890247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10045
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04843676745884644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0158017372391446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7769962830206916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5319423537389558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7211865060778483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4243351789485708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2206542112369636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5031403166164563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.633975395905785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7030685537987984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.64259217649732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094603495712418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10046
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13013278773048897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7469352661688072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.575461055147888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.057956710331015904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.622162994890601, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.10351781435888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10047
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24348344471470595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6086427443366715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.578709717661581, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3673854493112011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4574140244466937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3606408027735153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10048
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3063349248516025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3612430005768223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.768086054494415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09408677951471618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3163016967177879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7466293411252258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49109643975520245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4778301345198803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3090455856201735, enabled: true}
  - id: 10049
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.624607737869069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.232631717457375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2098823117252113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7081685515930969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6535764866094926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9777581999879794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10050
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0009961367679727218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7324427342918043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2023846299091545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570417296096942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7602946992471776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4357421139037747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5718867430001344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41123571287338434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8096886107869744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5808393306480206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094603495712418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3205260288651641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.540887673063376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5339564503047334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5319423537389558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8752067310694718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7459978830485365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9938835286529358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.345310939969784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.305924511144167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6536532318964933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2119322780230507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1143575737817693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8369961621634326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47586422807307116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7769962830206916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.279435569238748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1948206909977338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3321490202092336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2206542112369636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6610260073010579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.268761540889492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0805143853012291, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5655550203186044, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6536532318964933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094603495712418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 10053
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741433022752243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.400157600929274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5956745878974771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.305293852642203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.791617249475704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37885741773890247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2243705578959445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3991700048051137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.803762854065632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41733352840401894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.948953628152077, enabled: true}
  - id: 10054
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07965279675920411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6988722461495398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9832434894784157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47698967870282755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10402364820396459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06292793811868524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3066022688085535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.791617249475704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37885741773890247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08300299369718817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4296392428066758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3353985781962354, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5270261696129914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6623192558053166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.973985697782312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2679230504843179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.4781220872845844, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9175936717736912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.589132323167105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22796367009842655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6082643673511776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8012086102418853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.054051171898060746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.676066775300845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11764319102049237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7403535975667367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.705562780382884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14848816077289223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950877190072651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4369835321135347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5299276688352443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.817603569664248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6773922835590669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2918942749685981, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.9385869733163927, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6941862396900409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9484580679969006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11764319102049237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.367008416610644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1479291920871717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23485958559869707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9406147985450426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5299276688352443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0917515680492258, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1897767641853194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9175936717736912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.974342131190993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.589132323167105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22796367009842655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1349809211927022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.739219757964619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6837561922383604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0628952678644833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1988151727156229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.4799285994154237, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30877975607535757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2532813778953464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45800266869194073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.822017287318898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.589132323167105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18912136575691685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.146772429977102, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6434161754663564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3869015412993836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8019049466326573, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6941862396900409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.755474727043611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3846559047572686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21149554685807875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11764319102049237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7403535975667367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014218032036579231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.585981047200489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1312260820804363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5291829116243054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5299276688352443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.527494717965739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.008782707514905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6985406050069995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3869015412993836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2651012266675044, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6696202490536237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.573866424118507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10373642621891976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.855889821889134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1479291920871717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1312260820804363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5611472336884822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5074677705700006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5622619325499092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6773922835590669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9021285436466016, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6569981858579514, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9840857283207156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9175936717736912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3919436553426987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22796367009842655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.131390285281539, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.625750760383539, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5604966424891814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3869015412993836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1397351259591946, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6512033045378803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0424002383513686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4913702418465567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37069229113294455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7403535975667367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.426327526784721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.3550874651387685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0256194474550329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.146772429977102, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3869015412993836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2651012266675044, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8105513296395799, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9339569662488714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7963447499931675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7403535975667367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8883496962605086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0256194474550329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.958058749007154, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3869015412993836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2651012266675044, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6941862396900409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.18538407822818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9175936717736912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11764319102049237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1479291920871717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.701359972722488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22796367009842655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2087120606496933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4479967412555165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9778379384124936, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2460907749128127, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34646999461878697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9175936717736912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.557167073077906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.018345466885691497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.883339380411754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9161558962512386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8254350295641504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6036724697555101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.996483164963138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5333623819978124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6082643673511776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6187263697204413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3734352840350983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11764319102049237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0580369628528923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.513295022251579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5834582073446648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1312260820804363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0256194474550329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14468326907127427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9653609805461281, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 10068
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3751275210416495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9175936717736912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7403535975667367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5314670616571617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9671902994683097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.834704791338063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0256194474550329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.806747257627967, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.146772429977102, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6082643673511776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1518624820917882, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1502227758141859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9175936717736912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08610663283391246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.589132323167105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36744744947827623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5984506703402428, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7904248972484668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.505527537904568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9782281550304988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6941862396900409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16043712017447975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11764319102049237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.007692283809696873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.589132323167105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.450824420031378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.013271014613979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6773922835590669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23683920726697694, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.01276317060134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9268266331843691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5754639920839812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.290741024620768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8498365787737734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7215145586583225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6861865126333138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.243946879939882, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3869015412993836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2651012266675044, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8705646165290006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.138024750844573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11764319102049237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.579077386851866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1479291920871717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9999812955544267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1312260820804363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9406147985450426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5299276688352443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6773922835590669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6941862396900409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0038901661514883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11764319102049237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20331515390364185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.030694998875306245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1479291920871717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1312260820804363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9406147985450426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43756457722931685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5299276688352443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6773922835590669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14597419369986775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.146105387782921, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.585754297977317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9175936717736912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5581625966626661, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0443462502852629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7403535975667367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.485956401559558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22796367009842655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.441306016999459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6090926831910568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.302676734260567, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.146772429977102, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4805816490401251, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4989387451344176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6082643673511776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.220824846692593, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5317799344106513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4403375024911955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.284731940434376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.589132323167105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22796367009842655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3583546839004415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.314852819594602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4327185247559087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6082643673511776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4927621878988864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2532813778953464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7403535975667367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.367008416610644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1312260820804363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09727239013234068, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0256194474550329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6773922835590669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.862193610326863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3869015412993836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6941862396900409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4997917072469684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2532813778953464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.977092139677726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.367008416610644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.01685491724139801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02615830463091165, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8710994684736422, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.0746804083510644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2460929032813493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.060390702843148, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.44781421226148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6773922835590669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6941862396900409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7644701243741564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6933411752140675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.367008416610644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8477740274623843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.421520305403716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1312260820804363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0256194474550329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.0663182917130385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6773922835590669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5475089402394875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8407694874867406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.032457892112597087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928102335727548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8224545632966449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5763959239257499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3494061317764736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.149483108528441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.543949568145394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3094723371612931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4789922541377693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.589402815878612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.049708997025916794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3437461466311955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.106736866703073, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28079001044087915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873335278945983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3694695389204186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7362651629464085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.62508276298661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5523832910188542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5475089402394875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07784107401570883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8407694874867406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2545157753589484, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1798628910282523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928102335727548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7083134992455583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9259917658451946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4656904604599121, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7207690529855203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9045914455561701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27060514691891113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3494061317764736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4583427150922892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5996355101098261, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.017530455524545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.049708997025916794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3437461466311955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2428819055196607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14450887816041305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31512422315599675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.946466483147169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7362651629464085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.51092373729576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4441351820579601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1052967102691527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6032424014650289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6081473131345865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2228628615456785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16464301279121912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.087976172870205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7454023403563268, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2526785785199521, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.095175288685683, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8719088337345451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4656904604599121, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7362651629464085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9045914455561701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4441351820579601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1052967102691527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6032424014650289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.761353833284953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1011563509659146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5996355101098261, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.848934384388724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5986334213609312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4640056196568052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16464301279121912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3437461466311955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2527065646739068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9259917658451946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5308525527041246, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17211927605486985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.017028774322260576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.050463978746378146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5475089402394875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2890431915051281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2173394841505116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1445559578321554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2795651193763417, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06568870140898889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3463338857231544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8224545632966449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.477462707421108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0312823924679257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7362651629464085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9045914455561701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36588323806867784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1052967102691527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6032424014650289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.761353833284953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887510678172037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8739614910430487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.431128823395327, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16464301279121912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3437461466311955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13742381200925413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9259917658451946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.336781668404467, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31512422315599675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3233441333507416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7362651629464085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.51092373729576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5775436674047802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.56479677002981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6032424014650289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.761353833284953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2979137929182586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8739614910430487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7606021704614129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7063653510899641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7772202376371218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9729959802473667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8274128609012779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8999261499379583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9189176802244388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0181519100117344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.358687343062675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.129850806791581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9959831077938974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1829393599771554, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3214299415253699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5720518602619409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5060024666688865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.9060591233817084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9533651068735318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2673898969043096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1861320318341408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.140332704519322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44324646982459515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37019283440812817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2845469600212227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8459431197679154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0181519100117344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4206594221125739, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14291830583092732, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.680123048801632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.097460662717575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.129850806791581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09324729588758462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8444483972791033, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8999261499379583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5881487148164345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.320049904863027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2192638551430237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.005891729879586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.358687343062675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.981211950882612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8459431197679154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.905262917022528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6762093326823724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.566666930244718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5185730724595509, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.001103718022375244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.253780118566291, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2206934835027872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19676189261450372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07942528311880737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8465724087226201, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2759097411743712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.10761292989558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5686211676116557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.227543667246635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5693852610118871, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.68127112728448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46574095519259484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7750666485549771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.623280758062351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.271721501644787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.783038695206233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.033428304353332716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027951129084341275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8999261499379583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6886686687226564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9199980925954506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.593767258072589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6109464749050191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2911099097433103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3891247713571293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7221681929203572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2673898969043096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.515102968336016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.161649171502062, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.9982380168549225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44324646982459515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37019283440812817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1661644637346713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6931634863309286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6517803469207135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.560194255764096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.52668824519676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.553522692314636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2206934835027872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2693868192774177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.852135957005423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6385112308207135, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.713754874105134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.176551030750128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8444483972791033, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4043808980765707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6467354727903444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.1631226844885925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9850106380648257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39043165178128014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.023268506136318312, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5850446226573376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0820903647818758, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.24764741658483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8072950980898357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7130142827204922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9690826454772608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17834751543053196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.905262917022528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3113890969530329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2037851995336215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7923533307028512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5850446226573376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17635032112498927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.937546951826273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1953257361599163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1246384725003256, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28492543330465075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164952343074769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.972282994741223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9429843934729714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7989222697676214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07285217104927436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2206934835027872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19676189261450372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.952674956016796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5582921999737817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2965027857843462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21836755889921508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 15
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10009, 10010]
    representative:
      id: 9909
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7305402177317394, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8728040476588814, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2271092318407824, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.404523896466876, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9105578012526696, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8529984146741629, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.555334752256112, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6631396686466586, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.9792268020971004, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.48259832298885896, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3449453153854995, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8930792528391742, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.44543612861596316, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9103617830899257, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6385430566130348, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9963915745811126, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9945673537607905, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5828658608412158, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4091277370647824, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.1682831020084254, enabled: true}
  - id: 122
    best_fitness: 10
    last_improved: 92
    created: 78
    members: [10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054]
    representative:
      id: 9923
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
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.060381711338111765, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.06111698914302449, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5286568427464542, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.283254868328885, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4356300766423382, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2880628508986092, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6566525223701143, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3740756548966226, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.257242652345569, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.992721815477401, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.23960808655183852, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.42475668582219983, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.15922352299273648, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8110475847525884, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5590182641008845, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.062858726137191, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9871095194521899, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6443203049490753, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.03884470504046267, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.6194138008809165, enabled: true}
  - id: 140
    best_fitness: 10
    last_improved: 98
    created: 86
    members: [10055, 10056, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10068, 10069, 10070, 10071, 10074, 10075, 10076, 10077, 10078]
    representative:
      id: 9937
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.43494004694412625, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.1403700980115885, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3144937129542125, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.19304327003117439, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.06032048994279898, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.2745976307336944, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.8716206615639743, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2235407746586782, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -5.177536943764895, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7689208994636666, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.17115490267241573, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.24764838407199313, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 143
    best_fitness: 9.95292437700286
    last_improved: 94
    created: 88
    members: [10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087]
    representative:
      id: 9949
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.31512422315599675, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8644569784282035, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.946466483147169, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7362651629464085, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.51092373729576, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4441351820579601, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1052967102691527, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6032424014650289, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.761353833284953, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1547759047906715, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8739614910430487, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.1886364545001091, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5686057189897302, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.624926913358017, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.16464301279121912, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0928102335727548, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9729959802473667, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9259917658451946, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.7293934351037477, enabled: true}
  - id: 150
    best_fitness: 9.639379537001789
    last_improved: 96
    created: 95
    members: [10088, 10091, 10092, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3092232871326053, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.6528544728532895, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.3512348114361186, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.026507029351145267, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4861570965936285, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.001377863723152, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.891481401934359, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9609581450419815, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.467451574959968, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8009707409543354, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1956391551234182, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.9232338746781568, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6437657675043541, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.673965780908414, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.585701614904381, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.18928500348484856, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3340886716835143, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.1543299964937345, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8475915835599537, enabled: true}
  - id: 153
    best_fitness: 8.191905537411753
    last_improved: 98
    created: 96
    members: [10072, 10089, 10090]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.338834560270354, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8788113953528032, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.46574444705692264, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7830607673493516, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 5.665601960828827, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3087776144393541, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7732118620816957, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.21077477316363735, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.874042584038746, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7564735051634406, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 5.340204410068708, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.31962984254534055, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.10479100036332958, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.24764838407199313, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.8692512896904283, enabled: true}
  - id: 159
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10008]
    representative:
      id: 10008
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6754538980892607, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2240428868161306, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3383429001435712, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.0065830261079585, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0906334636678565, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.731643040329164, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 5.037797025932091, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4290399591020927, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7281523574981779, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.19076041022370793, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.800059766581323, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.04611724761143754, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3453088472398692, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2935936951440683, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0793906078205384, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3759741323458526, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4809551211731476, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.0146620153316937, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.17218799496246412, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.6069282450789624, enabled: true}
  - id: 160
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10057, 10067, 10073]
    representative:
      id: 10057
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6941862396900409, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9484580679969006, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9244890403944586, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.11764319102049237, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9053155525311911, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 5.367008416610644, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1479291920871717, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.36939796742784, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.23485958559869707, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.2336287084154434, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9406147985450426, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5299276688352443, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.0917515680492258, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -5.267180512303739, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.1897767641853194, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.22993111295761892, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5547114132675268, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.2055622673384745, enabled: true}
  - id: 161
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10093]
    representative:
      id: 10093
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.2759097411743712, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6240827818263492, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.10761292989558, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.49659855313228946, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5686211676116557, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.10135269588426321, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.651420138361059, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.227543667246635, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6885621901082635, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5693852610118871, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.31370934806004447, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7620311999164986, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3027234541156334, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.68127112728448, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.46574095519259484, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.529367278974286, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1875121424262378, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3895770901673613, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2451870508300486, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7742032903969682, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1364
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3101545376398219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4902503610673096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19098494302737717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.687335894554549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5156667452650782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5544858997122383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0392498550359934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6424411785310125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6695210814891712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3183872641823453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0983590967015294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6582218145938645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1056316489158158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1652312935898808, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0002051663499059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4253955481759313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9577854339831766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1088670935815517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.357864312647088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4862567430102704, enabled: true}
history:
  - [0, 1.111950440523201, 0.020462128358621184, 0.13107125166112052, 0, 0, 4, 6, 20, 0]
  - [1, 1.111950440523201, 0.02180452034538728, 0.13917854217024853, 0, 100, 6, 6, 20, 0]
  - [2, 1.111950440523201, 0.012334117115853463, 0.11107877529927206, 0, 200, 8, 6, 20, 0]
  - [3, 1.111950440523201, 0.014685510810647968, 0.115258373451591, 0, 300, 7, 6, 20, 0]
  - [4, 1.9862465441964416, 0.09002088080633035, 0.2742126201624303, 0, 499, 4, 6, 20, 0]
  - [5, 2.61031593135159, 0.16059646321315157, 0.46838785498325286, 0, 568, 5, 6, 20, 0]
  - [6, 2.61031593135159, 0.141199520148405, 0.44028610433166715, 0, 606, 2, 6, 20, 0]
  - [7, 4.038927168028807, 0.20110815618821765, 0.6137501888369694, 0, 779, 2, 6, 20.01, 0.01]
  - [8, 6.30457255236813, 0.22062222610691368, 0.9064456333003638, 0, 829, 2, 6, 20.04, 0.04]
  - [9, 6.30457255236813, 0.25856604771775865, 0.9452876925786349, 0, 900, 4, 6, 20, 0.04]
  - [10, 6.30457255236813, 0.2795712374693867, 1.0186639199282437, 0, 1000, 6, 6, 19.99, 0]
  - [11, 6.30457255236813, 0.2224540790488719, 0.8519306065250625, 0, 1100, 5, 6, 20.01, 0.01]
  - [12, 6.30457255236813, 0.2017227823720945, 0.8604650960821492, 0, 1200, 8, 6, 20, 0]
  - [13, 10, 0.3490906646186753, 1.3245518504575766, 0, 1364, 6, 6, 20, 0]
  - [14, 10, 0.3100195342219106, 1.2628852264711865, 0, 1429, 6, 6, 20, 0]
  - [15, 10, 0.6705839284330706, 1.538697061674108, 0, 1513, 4, 6, 20, 0]
  - [16, 10, 0.8554783265075961, 2.028751045685902, 0, 1600, 3, 6, 20, 0]
  - [17, 10, 0.7875869012340463, 2.0757244070336274, 0, 1700, 3, 6, 20, 0]
  - [18, 10, 0.4912385257652829, 1.6432626458384463, 0, 1800, 4, 6, 20.01, 0.01]
  - [19, 10, 0.44084353224425576, 1.7153316295288208, 0, 1900, 4, 6, 20, 0]
  - [20, 10, 0.569425970983778, 1.951710726764041, 0, 2000, 3, 6, 20, 0]
  - [21, 10, 0.44604492676753876, 1.5414231924708208, 0, 2100, 5, 6, 20.01, 0.01]
  - [22, 10, 0.35596202245697584, 1.30653030802777, 0, 2200, 5, 6, 20, 0]
  - [23, 10, 0.49249530213685816, 1.8563063116913496, 0, 2341, 7, 6, 20.01, 0.01]
  - [24, 10, 0.270346066506246, 1.246204767753248, 0, 2400, 3, 6, 20, 0]
  - [25, 10, 0.2386512515084577, 1.2680837600040578, 0, 2500, 2, 6, 20, 0]
  - [26, 10, 0.1672343006738673, 1.1673838955026703, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 0.23019901034142692, 1.2553551470999016, 0, 2729, 5, 6, 20, 0]
  - [28, 10, 0.32790605884174423, 1.538783071150716, 0, 2800, 4, 6, 20, 0]
  - [29, 10, 0.21048267480673374, 1.1753780222864838, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 0.5729026216256924, 1.9219924824059298, 0, 3029, 6, 6, 20, 0]
  - [31, 10, 0.7977403176300782, 2.230240443899369, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 0.7733300502905383, 2.153948571961692, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 0.6008779977020562, 1.83120933876203, 0, 3300, 4, 6, 20, 0]
  - [34, 10, 0.7852848871415887, 1.9755328427898577, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 0.764342283351229, 2.1730559061483796, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 0.9393605771104623, 2.3901242465221304, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 1.454087864076712, 2.952904128496635, 0, 3700, 5, 6, 20.01, 0.01]
  - [38, 10, 0.994004800404584, 2.4619294689454634, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 1.0666574368166288, 2.483889780725036, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 0.7808881143790036, 2.1621953017488176, 0, 4000, 4, 6, 20, 0]
  - [41, 10, 0.7304621874417303, 1.8420131451748663, 0, 4100, 6, 6, 20, 0]
  - [42, 10, 0.719802689855092, 2.2226803520834206, 0, 4200, 11, 6, 20, 0]
  - [43, 10, 0.6451084376519693, 2.0169031417278247, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 1.100631024134641, 2.5129761747274584, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 0.6539616391717732, 2.0024142217127903, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 0.6927700600781721, 2.1806592245823313, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 0.6911596728286058, 2.107656134966922, 0, 4700, 6, 6, 20.01, 0.01]
  - [48, 10, 0.9875736716580177, 2.42566832760227, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 0.8238150581827329, 2.3645669583490494, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 0.6380579693473974, 1.9963537702368959, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 0.5837095650045359, 2.0009272192737826, 0, 5100, 8, 6, 20, 0]
  - [52, 10, 0.469717457530375, 1.8898131906892528, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 0.82672878105723, 2.3333389544447143, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 0.9486728171672025, 2.265907953965863, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 0.8826456880523708, 2.409154684835414, 0, 5500, 3, 6, 20, 0]
  - [56, 10, 1.0487682220938328, 2.507597943891369, 0, 5600, 5, 6, 20, 0]
  - [57, 10, 0.5546158079476858, 1.8129317069027158, 0, 5700, 3, 6, 20, 0]
  - [58, 10, 0.7835870401341896, 2.2775001100908217, 0, 5800, 6, 6, 20, 0]
  - [59, 10, 0.9156577318782338, 2.3584894344306515, 0, 5900, 5, 6, 20, 0]
  - [60, 10, 0.7040260310921512, 2.132328176804993, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 0.9705516670651722, 2.6371527849514784, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 0.8829988665360347, 2.234584464763513, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 0.6484107579841916, 2.0147372547587623, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 1.0112306166531235, 2.2469184430412175, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 0.9886564406598376, 2.432958156342775, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 0.8778407617631383, 2.3768805514989078, 0, 6600, 5, 6, 20, 0]
  - [67, 10, 1.3427117597258664, 2.804510246855613, 0, 6700, 6, 6, 20, 0]
  - [68, 10, 1.2770967658940862, 2.9196770028042454, 0, 6800, 6, 6, 20, 0]
  - [69, 10, 1.1039428467212795, 2.6967709397402837, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 0.820884835490776, 2.1019645209848474, 0, 7000, 3, 6, 20, 0]
  - [71, 10, 0.9868970261492126, 2.256789389055201, 0, 7100, 6, 6, 20, 0]
  - [72, 10, 0.8887321254268116, 1.923167119407049, 0, 7200, 5, 6, 20, 0]
  - [73, 10, 0.9344125154048528, 2.2105870986086127, 0, 7300, 4, 6, 20.01, 0.01]
  - [74, 10, 0.6398807578629403, 1.7876111025118848, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 0.5214751951897721, 1.542114123856857, 0, 7500, 5, 6, 20, 0]
  - [76, 10, 0.694151845278412, 1.9761997858102636, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 0.9190335492695919, 2.3967100538634325, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 0.6795987689767137, 2.1297820942109955, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 0.5160133902319601, 1.5542716564526393, 0, 7900, 5, 6, 20, 0]
  - [80, 10, 0.8580406355306494, 1.9665313300741576, 0, 8000, 3, 6, 20.01, 0.01]
  - [81, 10, 0.741204254568387, 1.9764708990483952, 0, 8100, 5, 6, 20, 0]
  - [82, 10, 0.5662298682338511, 1.6472762501790341, 0, 8200, 3, 6, 20, 0]
  - [83, 10, 0.5254401218692789, 1.677884668699836, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 0.5524895642838781, 1.7123141152257457, 0, 8400, 9, 6, 20, 0]
  - [85, 10, 0.6618564956635403, 1.7754161265803508, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 0.690228165933504, 1.878672400240466, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 0.5743992333566812, 1.7030075726075309, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 0.7002151297410824, 1.6988902376238613, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 0.9640782195800119, 2.4346716212908626, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 0.8786308861639615, 2.297560100433425, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 1.483501079443827, 2.747389527615982, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 1.5411824681206057, 2.8934579770403177, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.3885615815769092, 2.9832882539105934, 0, 9300, 7, 6, 20, 0]
  - [94, 10, 1.2194481777255148, 2.8815905188844995, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 0.980199859324645, 2.4167135385954457, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 1.276177289536243, 2.608549915079649, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 0.9261735557374096, 2.349582046062188, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 1.8080479627122075, 3.233470102150708, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 1.1945725466259023, 2.6432879940772387, 0, 9900, 8, 6, 20, 0]
# checksum fnv1a64 0055f6612d87937f
