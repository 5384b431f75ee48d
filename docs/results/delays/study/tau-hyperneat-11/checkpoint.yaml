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

rng: 16640258284963398356 2319997070719591418 12735637977102571753 3328777194657991765 16867239200225509063 1158081228124573465 11696276644723751632 4592555994244693807 5040301592059783610 2788699895146698320 17624820114991540696 3799430808715371874 14364625150110817783 10655280739256450252 3769465875278234888 3129914198480648534 4597985985123829268 16822808966650543614 8229055530474575926 17196538852345694140 5767691007220940774 8934133235287940636 17061602374045747085 8894838668936279844 13463782609269182818 7777083332243297768 2101641840855177064 13742955527856147631 16092105085513084438 15126035439519842862 5190963724528820047 2598988121367671676 15817554807897458914 6743483922995314585 4531475254111434329 12058282234946575542 9065938594091444485 10708826298035463909 15967491804961290629 907822610915274017 3057236286119030954 9088503761438688530 12963317190208518002 4461831377079595278 2544358257419938026 1132820445007837979 8104539164005620052 10557607870685439424 9301748370050553545 5254742442114416489 15350097235273665066 10547581128952215560 4893955717191855652 11504048378739840741 769107535695135036 2275590293386099393 2268086710404591137 6635049094505423476 5070093009531457369 7998768340236770345 11158030564990672411 16977701400605354160 8636956148081645523 5745399810868309470 280859045469619067 2533804956229695532 13073034364084088106 18088157209633098813 7278830557535309749 4463810081594556513 3124111858300050236 9886354156301923957 2078175973153125413 10785078069397227668 3888771772512072369 3368011511836089757 5130738092789711601 3607670622004204491 7937975652934582753 9604649388159199260 9518649416514276014 4985294511004032618 316768995998287889 8123341815928461330 8166332381962118785 7771628228788415294 8240713170822191231 676758581651719062 16630720055334667867 4807653110812130583 17388289833088908294 15359713192296664736 13646433843122118473 5487687496935794320 3961471584047520220 8396382101763119583 11811208474386455581 3219021507294037514 13866057168676884792 146294082620077075 1156753313325764702 2841595518547989002 18420356100768536182 8146567168175898961 7829928040648783998 10357535472149733518 13219401592738224441 4001212914517717669 14382019920596069706 3990862361907031447 16621166308707293401 5818384170316521020 10614861241156723493 10996307305771887231 7316555645833899720 7357719422911602089 1741183734057373026 915218788471524457 5144806788246490394 16822071475745333485 5698541295693742302 2419615043376185279 5896242972606984004 15723260132045185232 11535695743100003235 9628898176340957821 10754671260946295473 3295559993519522143 4550538978758468312 412277067275698805 9284483558304602213 14794034188745782999 3587809519832543079 34519386664399950 16625302526327924204 3295841340985060159 9657615778056154993 9629577783793093455 9239826200039180460 9053951736142108850 1812091900833296959 15570283971924572736 10982883923952723724 6134518722094524451 16671022418746981269 7665128267522444486 15796901492722284641 848068990419829806 4633494479912421209 560693556301394048 13402069955858601375 13871780214916865737 16833251956822249493 9540616273543867243 1645408151988851183 2462435810695758779 8055409633798090878 7086669328542578411 8336728885984012597 4230111616368299273 1662449695434176177 8691591758043081569 2229220654948878367 4839934661149920682 11874251447589326977 8108309249713420527 13573827992873799346 7089205335926942111 6766907145192710778 4428778488647056951 8245430450207972182 3517549772664858579 4400032583848104948 6499963401862818340 13489575663458758328 3826984952292471410 11221597139226143369 7224705692247504309 4760066913959655235 11656784384935994055 4106410169060357047 10020418902823861413 17385897684801482540 11882598836908515155 2516742286584690350 7054409367039755287 6434774884611918836 1477102918078891173 15684980661121051410 2374401400990493458 15771496105828297834 10366211463899490001 8115086285998123003 13719267548165687002 6896638433531201556 2620275188230966454 14852906574307845808 4558477482466541942 8938529416894084890 6906087107974689036 13545298270797386239 6617375140431577960 15005939203393644899 2802009691084315463 11345107150456908501 9336573654844159185 3382249212134837026 18136886258265868339 12728340385503656886 10810834595488337978 767189897397819716 3833987557371579938 12604029256899390562 14539023087653513354 6166019281147746770 16661114192565927908 17560605150024587506 10012588377255346509 7968816297781312014 9345759842841105860 639926218819595267 2725202687740329482 1223297783331743608 17115233822837585084 15080563175662690568 2052674558611781004 18032297649925301830 10091186594378720377 9927762145922144758 10309967064646485562 1405295086851611413 6718286973564316456 4137499951369666772 7573303240870626168 15607430191354947600 13271471363960948721 18335884714452415913 5665438622104580478 8174926473906486106 4333304400572958555 12074199572297146772 15037628849605136013 12046806509833176899 7916538775467160968 13742127395043233303 17039970580486327414 4574205214349167295 9868784107051927670 6185161312183269704 17115763966799937453 5117761560792618359 13207886266682351356 15072084311236109552 16964835645303543448 2435467625821949102 7048783090802654589 11141628979097070017 16184182578378724096 16948245075749940942 530605550921442952 3123886732650336384 6473228784497924196 11179762190183585258 13094317032023890210 13306765030546641869 5922388232554530413 17200687276593475668 9207952624573885615 10211812691528617833 15162733262779289603 13618566508241860149 8852697130051202824 3479458636816660172 3578098015325899933 14370374632894932380 10940535694681454270 4939620198222428852 10049052959696763506 17569851483054337015 6309669483910962517 935161362660151804 17677077487681990092 4688803378593815559 15097960689555208654 2894615598918527892 17611044812959649576 15294697974239783900 1832087155232296369 1496397812954206559 13431169669342764410 2967331512009782755 12861510994703405409 8448350460310000132 11689713311472842277 2764602708713934216 4627776751404094453 1053147790534237289 8131992163729726738 3320478210437438949 12507302732360583102 1141092377446153233 7338758550839267135 2653837504839141539 4628989002725733719 5109781502072686857 2349491481450113502 7276376067037677166 725477784403910797 16824064839112479136 7601013725807048756 15337487187569313818 1674910250845045457 221
next_genome_id: 10100
next_species_id: 205
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 5, 23], [11, 8, 25]]
  splits: [[0, 8, 11], [1, 5, 10], [2, 5, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0542000235382365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.948790567993193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1978991493441065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1847322397293176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.702845204594674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38430569792098823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05434576140788999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5017852755086455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15650440360947515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023483018203057426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06502556074224453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6271920733885936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.948790567993193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1978991493441065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1847322397293176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7655747968205168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.527181474490689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03168322674262247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05434576140788999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.554747527440349, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3934958966459642, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15650440360947515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023483018203057426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10553548691820872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.424375331311177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8575304433875046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6527704764216906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5312756637108413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1847322397293176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05853734467315114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.073924797177263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6307005976540463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0345312270015556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46983261972395635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2091877662426902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9206482451200967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.619596710603172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46121196195419206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13736376251729687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0542000235382365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5317503352538087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2799608945754541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5166174059840347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1847322397293176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.702845204594674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0375214541524647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05434576140788999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4625448244319532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5017852755086455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04006609286038115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023483018203057426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2087212226788273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06502556074224453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0542000235382365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8431150526853917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1770509959188193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0057091342401483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12443409837496433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38430569792098823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05434576140788999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23524105113924287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8672161769597523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2363618305359396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15650440360947515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023483018203057426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06502556074224453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0542000235382365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.948790567993193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1978991493441065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5343464107744187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.729791543256242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38430569792098823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05434576140788999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7192232110263557, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5017852755086455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8060461425902754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15650440360947515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023483018203057426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06502556074224453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.424375331311177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.418098153936495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5312756637108413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1847322397293176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.073924797177263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6307005976540463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33342736684246793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4286796420029112, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.287971935583172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.220323773503053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.619596710603172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46121196195419206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48481746040229584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.424375331311177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.854231391542137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7332321851271144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2078916899262384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1847322397293176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.073924797177263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6307005976540463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.568808429071263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46983261972395635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4509028765774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8281163095357025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9206482451200967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.619596710603172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9611746695584624, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8987964778203803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8822935318261558, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0038988643410915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.948790567993193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1978991493441065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7290134485253843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.702845204594674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39241155309082953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05434576140788999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3133237140382508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.227527846626092, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4953866011917712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2515518532709824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023483018203057426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39319183856736717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06502556074224453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0542000235382365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.827738942780879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7766705512232495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.129156545972649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.203133814135556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38430569792098823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05434576140788999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5017852755086455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8897082742615168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023483018203057426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.573707807950073, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06502556074224453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.636834750553619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01571903217986459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5053702290277976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8642582077029146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7141411899075407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057573043871676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8865908456958795, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.131058552761976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0618024852952557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.959223412802261, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0749506493401153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4471109862149729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2515133449598913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5780407583075413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3063761339645104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.934621447313948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5334937781987438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05122729486608435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.114897002447502, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35960457942713786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0618024852952557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.407571101561367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01571903217986459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9354189675687097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7141411899075407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.934621447313948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2948976498658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.452803482776214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6874484549129285, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.959223412802261, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9906840040066529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2545633413456474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4177000254587786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6054866008779292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.702439052473915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057573043871676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3174458535357174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0125961922335165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3493457953474923, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3347752613295936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.918903276205612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2068183897371205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0902903893522971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3114480108369765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8642582077029146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5617900816017912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3784379886729847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7020977122060217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0989248347891423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09000454636622246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6644388726919266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8865908456958795, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.918903276205612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1846645222076546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1252750983651945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9318110237475967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24404584185326028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8642582077029146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5617900816017912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3784379886729847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.024846979110655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0989248347891423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03375209740697205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09000454636622246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6644388726919266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2923252162934316, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9945118551068908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.918903276205612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1986532606041551, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24404584185326028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40086732058299457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3487890538226147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5617900816017912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3784379886729847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7020977122060217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.5177390826879105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3291760327098072, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6167111328238792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09000454636622246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6604561899155927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9309291871592542, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.346855770485873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0618024852952557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.959223412802261, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6516809515106603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38477900091435213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8738606496049635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.702439052473915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5617900816017912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3784379886729847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7020977122060217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09000454636622246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.024875319152360742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5072652407978004, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.131058552761976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5913725236715064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.918903276205612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1187378507594121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24404584185326028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.207456835236868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3784379886729847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.934621447313948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.38382298600852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0989248347891423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8865908456958795, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.636834750553619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9079176048534116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1187378507594121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5053702290277976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5087304613892941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1689764508682543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5630342700305682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057573043871676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9694575816375128, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4014104365505045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2789420204334023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8230229902701869, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3950314511313016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0041847920827491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1449723767987383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9539641901299816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3529329695179833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5894265841769222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6226642870717343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7892148169009874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1306207522147118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.006617029650597073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.248089974192752, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7509042216351685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6065451821315775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.209216609475881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.211259531206651, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.043896547462284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9989262340314462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9768810560396224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22436811196993295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42448530270171525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6772315727321607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22840251528471223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.006617029650597073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8480360925213226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23868027674485848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.209216609475881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03320377183235734, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.921984689978157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5749752092063898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5821562795538877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3444180379923307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9979170972892426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.064816171166179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5894265841769222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9919099262748647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1797785935789476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11239375460097784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11444671045453436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8716021103217249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9871409466834764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.209216609475881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8590842168662463, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.043896547462284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5821562795538877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8430789595621913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9979170972892426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3529329695179833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5894265841769222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6226642870717343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7892148169009874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.537218045556801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.033389770358633275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.006617029650597073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.062785854634979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6720721589429215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8394952505688517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.2910684776237646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.691841633659305, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3950314511313016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6355930942659789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5329347942096194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2514477049719184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3529329695179833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8956378071704684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.049904224408058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1306207522147118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24368037430667716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831432444176508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.609931969832049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2585690028945002, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6065451821315775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8300195512352095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9108986790441904, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6556625494180037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5539690333653822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.760529048788197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.977974160725611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4824314741050924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7947796992119311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48916140747487113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10577463130592402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43154664097630163, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11239375460097784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.510542100144468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0418467284901256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.209920801230447, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.977974160725611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4300275551899713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.026472298667449323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8480360925213226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9871409466834764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6377403609871866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21707011551554492, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.043896547462284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5821562795538877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9979170972892426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.547880951432525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5894265841769222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6971339239320218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42448530270171525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.793843885358134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08050021229386822, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.006617029650597073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.371210718400893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1638899414342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23868027674485848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.209216609475881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.211259531206651, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0836475537998864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9801969393433965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9979170972892426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.796522891000837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3529329695179833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5894265841769222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6226642870717343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42448530270171525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8487594598957064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3026429657457003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9999185064613675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3268438387262638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.423751238147221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6720721589429215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23868027674485848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1997242456521353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.211259531206651, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.691120133656779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2052574484654803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178758744727985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04388963658478573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12107089507209201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3159413082946063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08584557750495209, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.031046691135430793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6829325610691701, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38313642566995804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.517035308672519, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6622149636937213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.002355963933078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7793649191920744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178758744727985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04388963658478573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6524086683979251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2653858939702931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9226396994207906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32196620921543184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25470785646883753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.004084806908640104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837651808822176, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10074150161221279, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7961078241563975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2922271045966809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3407517977970993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3808340263681445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7836201544795267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.645175632413151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4563434526088441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07101901093875385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30309228801074606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2922271045966809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5178727323125527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11551028470426788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3777286660576906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.691120133656779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4206005542544884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2052574484654803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5069052303754904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178758744727985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42480351312009157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04388963658478573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5305469532429097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.691120133656779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3015422060234798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.218138544502898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2052574484654803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2922271045966809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4858122484584295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7461815897999404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22130689369762724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.691120133656779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20612264964594762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643973876771431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178758744727985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2019595616624965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4747366682033543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.349507909916365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27689317585025774, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.691120133656779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2052574484654803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.638971597173629, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6864896589000435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2922271045966809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22083636159887488, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8158730076618874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6943692906634045, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6269410215124007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2996130817959104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178758744727985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04388963658478573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1922741358548894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.691120133656779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7217298357175838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2052574484654803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.24998596603712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29397001949588486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.011465631554184716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32666983734536403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2649546004826333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3274512468003663, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.691120133656779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5479252878094254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2052574484654803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.662727969357698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178758744727985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011628183792141145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04388963658478573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6038147762504489, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15775595403508566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4611539880999571, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2922271045966809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4753106178714956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2767237561075913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9583875430411298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8116604688096685, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.691120133656779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8721959340620047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.469784141894793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2922271045966809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26636151123588747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2288541384676516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6847914682015134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3896964193628065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1587710388644568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05760281998777522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08094109175719533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1060331451668215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1615141374165816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32400226196697296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8918635693003513, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4189655325771513, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.091447650570917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178758744727985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6165465322633583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20916329928949629, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3773356419257956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19825760246762425, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.691120133656779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6644950909432743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2052574484654803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178758744727985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23833125445169906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04388963658478573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9537516089343496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8209498901120598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2052574484654803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4234423721279792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178758744727985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8632018134772086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.153966103621429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44920162529712787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5484434353880334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7524385724540888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.725706534057813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2686107134735601, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18447339359258375, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1923876550870056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12287828730462569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45631967832748255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3694737206396477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3875391231267118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1517313745248425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.553935220767101, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8416568165397428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3387422276120282, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1138110260051652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.307960735002986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3687951471957017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.987416945570649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.648021377043438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3085725856914652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383592803041029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1971267775723407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45722865680010616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5608427539787626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04552474271596846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7377289068832622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7474439123741008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12760879258391855, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8007719755568876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5351195706031454, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8107550114830778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0832888091940367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3204764829225555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.012940024356401035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.120069168861256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3140769999081043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47303000277730267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3832862840173408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4897450556141578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3625925586184162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5608427539787626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04552474271596846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7377289068832622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7474439123741008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1639336266144868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8007719755568876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5351195706031454, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1977206531783209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.371986756933773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14820990309760182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5867130535419975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46010684897415666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.268228451705725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383592803041029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1971267775723407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4897450556141578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5608427539787626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797922449324204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7377289068832622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03276004888241857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2511882320070917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9592260588691216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8007719755568876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5351195706031454, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8689276408971027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7381120320808829, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3481859408278796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1944959518662506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4817769933623184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4897450556141578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5608427539787626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7216465305283215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7377289068832622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7474439123741008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9592260588691216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8007719755568876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5351195706031454, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7934824302639651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6530117633769663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7969036864976395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5108095815497986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.433538775123955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28363836319122615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.458202698918278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9779327808797154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383592803041029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3982304923779654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4897450556141578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5608427539787626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5559829907113938, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7377289068832622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9620850769305722, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7474439123741008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9592260588691216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8007719755568876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5351195706031454, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3585382402875695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2075499349811514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7954803690797875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1655323452834594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3264973512910716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21596780386686673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1971267775723407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05240927445853516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5608427539787626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04552474271596846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.510276450299267, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7904328791125691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9592260588691216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6009728832683003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5946693145811541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6790027154715683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6994560794037651, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.964764063403967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4508047160139811, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5937241775594417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7365506624387934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5864678212988617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23401607327746077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9938597817441063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8842230793528043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5611087925486359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1393311004390494, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4949240619745282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383592803041029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1971267775723407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4897450556141578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5608427539787626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04552474271596846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7377289068832622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5368247684271408, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7474439123741008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9592260588691216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8007719755568876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4871514963773123, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6317548316033568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5054032109460207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383592803041029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.080860823519616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4897450556141578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5608427539787626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04552474271596846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04322442534900861, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6536010556931764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9592260588691216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8283085253089137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5351195706031454, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8260354948426756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23613478131028337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04552474271596846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7377289068832622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7767699804604596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.414916656522232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6287836460640641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1425854102969748, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.934277997055979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.098259284352914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8708783615795694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18880019688740082, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4354521986728167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16325773777251293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3743947736035547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.735329946189931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35626097829578496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4897450556141578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7377289068832622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6579845192734959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8349218057982659, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0975296949814572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.83022001071551, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8694810993903288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6115874524875907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383592803041029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1971267775723407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1570177130331425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8048612339544781, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0390375068545676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7474439123741008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8700974353755238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.078139822994693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7764907959776904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383592803041029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5950110584294563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6764964915832186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44908889152958925, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.875478275701982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2434652100331693, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07325684141631195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1971267775723407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4897450556141578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5608427539787626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04552474271596846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9832458382092432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0273081568828846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.078402343470581, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8007719755568876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28383060538895455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.235157997100171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.273304046992939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144602510319066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1971267775723407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46976818857689095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14483353752784234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7474439123741008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7114119079331211, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9592260588691216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5961294568026605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1036036359203358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8040009230723728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8924546350662479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13449785325482544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23178839906658072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0613926273544227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.946170295687493, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17297948666989083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4200442027391837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.176359176285976, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.700410339283308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7095085002126464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8525463766473202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.032553818323387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.696378120557099, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6914830619869512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06711769974821254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.729936684859068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8575703247930737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5961294568026605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.083546535328465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33567096532641255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7759479962828706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8525463766473202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6729736471834205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.463644574565169, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16980979631402765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.729936684859068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.165838123757203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.043468295130747694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8199131160764905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2135157348649808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.030168070054696905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8909646035799555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4187499940643591, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.662190770382237, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17297948666989083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4657169616726378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1836175903245967, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8562714486855353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13449785325482544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6525012113166206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.133863798640264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0613926273544227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43096772825140395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32846863353091715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.483109361123771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.081030634258006, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3294414889935351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21753541567543933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1011696680604446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5770725910447934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.700410339283308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3188633251297124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8868932379787147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6573963581861979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.032553818323387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.463644574565169, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40271039914697154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06946947617626145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4657169616726378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21413194595683416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8020358568042845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4769795899997364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3741316557548469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2791811776403756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2079035839573358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5089744217037542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6127210248290743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21799633460915843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.628642848548557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10331499563559948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4794996821703779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5263101234874241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.557191744466665, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7837009179015824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21413194595683416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.115170487607498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4769795899997364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3741316557548469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2791811776403756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2079035839573358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.047740095298839, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4400510431082976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3783565496272572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6869148831278751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21799633460915843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8496431232767776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10331499563559948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1143100795026117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5263101234874241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.557191744466665, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9627675960858464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0784725223586815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7922375761564528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5792543854738503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3645251650724886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.039617446037244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32722536020312176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5363189362398222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8831225440540194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.007961153051530168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8573182201737154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.282344972554349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09446604147086507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5622433441629203, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7082997467394123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1775192721792393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21413194595683416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8020358568042845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1756037760907982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3741316557548469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2791811776403756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3877876126897246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4476621184727505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5089744217037542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9296334699530981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6127210248290743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21799633460915843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.628642848548557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2128469911999828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.69212843152166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5263101234874241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.557191744466665, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23540356310314503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8020358568042845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.942633279795254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3741316557548469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.688049187837087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5089744217037542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5363189362398222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17442542572882067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5301917597429633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06177594811733919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.628642848548557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10331499563559948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4794996821703779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32455979965229853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6265887437618698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8020358568042845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4769795899997364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3741316557548469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2791811776403756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2625260774651323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5089744217037542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6596328931623741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4619332914103481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.628642848548557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10331499563559948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1762667400094904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6014835534481124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.557191744466665, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9627675960858464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21413194595683416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.108681035231427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4769795899997364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16660725577867153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.039136881084345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.559098501643846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47981334914593504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5363189362398222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32736926620557566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15126950523444427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5445643478667117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08176011073484846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7082997467394123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9469887794693942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.557191744466665, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9627675960858464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0784725223586815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2751476165535254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5792543854738503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9828090120945527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.0265637347956345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32722536020312176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5363189362398222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9329343843212776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32736926620557566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8573182201737154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11683373386117596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3908255573084354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7082997467394123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5136953171737861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21413194595683416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8020358568042845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4191950550580299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3741316557548469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.226580769058254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2791811776403756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2079035839573358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5089744217037542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6114442361180361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6127210248290743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21799633460915843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.628642848548557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0515731300404878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4794996821703779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5263101234874241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13103736040629133, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9627675960858464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0784725223586815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.173843777754525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.660046888340287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5792543854738503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5395377805912798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32722536020312176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5363189362398222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8831225440540194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9821304561926971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8573182201737154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8197774276666743, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0504759565232404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5472218993632252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.018301976196472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21413194595683416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8020358568042845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4769795899997364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3741316557548469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2791811776403756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0104483733678005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2079035839573358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5089744217037542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6127210248290743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21799633460915843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.628642848548557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10331499563559948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4794996821703779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5263101234874241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9076739184222586, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3127500238231988, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0784725223586815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.774387196842675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5458751804535917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3741316557548469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5089744217037542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3820639267660088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8001370106069399, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7548792543900253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.628642848548557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.177164505138573, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5263101234874241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7288833109163412, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9627675960858464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6133177964624207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5659313843952658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3075695715805815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32722536020312176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2307536255312823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8831225440540194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32736926620557566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47512073430729296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.262868396990339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7082997467394123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2365791767565515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5020794090759829, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5788717663473597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17017919746126098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0741477301426778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3713642794538583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11276700054014599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1699553655679953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5089744217037542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5363189362398222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32736926620557566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21799633460915843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.628642848548557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4794996821703779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5472218993632252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.557191744466665, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9627675960858464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8917438213362685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2751476165535254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9801595900092135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.61595921192843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9849899760287788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5089744217037542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8831225440540194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2699215282263334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8573182201737154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5177240421745216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3908255573084354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7082997467394123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5263101234874241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21413194595683416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8020358568042845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4769795899997364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4146657840423345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7018970733231011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2125230282582862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32722536020312176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5363189362398222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1396197359859203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.340807637528261, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5885208183297843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.310829100315283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10331499563559948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4794996821703779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8163574064906363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8577068964368191, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9627675960858464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0784725223586815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2751476165535254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5792543854738503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32722536020312176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4339988685647237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8831225440540194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32736926620557566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8573182201737154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3908255573084354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30199965009188795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5472218993632252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6561111435352163, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9627675960858464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0784725223586815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1145239341471984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6951278591082666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.323598901105614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32722536020312176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5363189362398222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8831225440540194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32736926620557566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8573182201737154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7345521693818113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3908255573084354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7082997467394123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5472218993632252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.37758105233207717, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.631774654000085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.018546558414505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4130933150658085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6913739749703796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.965964125930971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.857265680115557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3246844459069025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.086373660593921, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4615306894137404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45258029718265236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.047547300407255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8137520562037143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.615509289323008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.61043080618906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2747654720160262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43772825420467765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8991015713869381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2985094555768781, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.631774654000085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.349305829237421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9721537950375436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6913739749703796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.546181620094471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.857265680115557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0501122403384109, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.501005993608864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4615306894137404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1692990955639594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5334633289535702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.053667614287491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5605660387575746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.61043080618906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2747654720160262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8565167886670126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1604706814753737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07552070272484424, enabled: true}
species:
  - id: 62
    best_fitness: 10
    last_improved: 38
    created: 32
    members: [10080, 10084, 10085, 10090, 10093, 10095]
    representative:
      id: 9902
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6691337844368213, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.4295091660003543, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2751476165535254, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8590194197051035, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.9723279961476283, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5038056636100858, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5438224202309438, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.8345796863465913, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6061267820557967, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7781750342641878, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3558398826528073, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.196960751918719, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1782113818242982, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.41730458556431316, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 162
    best_fitness: 8.32894891315426
    last_improved: 96
    created: 77
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.0542000235382365, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.948790567993193, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.8053984188998466, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.9350118114146504, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.702845204594674, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6307005976540463, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.042236157101386, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0105667066429667, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6573129543097176, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6600942005935263, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.15650440360947515, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4135239581030376, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.6277445498868595, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 172
    best_fitness: 9.782229203804164
    last_improved: 85
    created: 82
    members: [10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019]
    representative:
      id: 9927
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.0780643718294334, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8333933623991521, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.1682057244889474, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8408990219744309, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.534454244219412, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.702439052473915, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2180093222151172, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5518928544970818, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 5.337969325891001, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.2465719158310513, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8230229902701869, enabled: true}
  - id: 176
    best_fitness: 8.860179361667033
    last_improved: 92
    created: 84
    members: [10020, 10021, 10022, 10024, 10025, 10026]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.012805849690438964, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7723671423889109, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0563276362961733, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1518665997404297, enabled: true}
  - id: 191
    best_fitness: 6.139629569121335
    last_improved: 99
    created: 92
    members: [10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047]
    representative:
      id: 9954
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.15599505683139, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.0028454005488541823, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.04375879281929407, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.128997013207957, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7533353434125573, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8063219630408158, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7176398535837857, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3230494691000487, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9797239832914737, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6362226434452452, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.707559791322441, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9687745473306975, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.013072287740886, enabled: true}
  - id: 194
    best_fitness: 9.782229203804164
    last_improved: 94
    created: 94
    members: [10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 199
    best_fitness: 8.080016425514225
    last_improved: 99
    created: 97
    members: [10073, 10074, 10075, 10076, 10077, 10078, 10079]
    representative:
      id: 9981
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2911871054821531, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9286055843597827, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3329167235785417, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.53914613952409, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.05353942092732933, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.12540332686995548, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.12943786951708883, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.027858271857059, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.615901579446374, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 200
    best_fitness: 10
    last_improved: 99
    created: 98
    members: [10081, 10082, 10083, 10086, 10087, 10088, 10089, 10091, 10092, 10094, 10096, 10097]
    representative:
      id: 9914
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9647248057008967, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2751476165535254, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5792543854738503, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.9723279961476283, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7811498295824595, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5385809695978284, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.47534978420761664, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.066988364438426, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1731164913091625, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5472218993632252, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 202
    best_fitness: 0.21438441681089415
    last_improved: 99
    created: 99
    members: [10098, 10099]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.631774654000085, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.349305829237421, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4130933150658085, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6913739749703796, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.546181620094471, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.857265680115557, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0501122403384109, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.501005993608864, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4615306894137404, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.45258029718265236, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.5334633289535702, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8137520562037143, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.5605660387575746, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.61043080618906, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2747654720160262, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8565167886670126, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8991015713869381, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.07552070272484424, enabled: true}
  - id: 204
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10023, 10027, 10028]
    representative:
      id: 10023
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.043896547462284, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5821562795538877, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8430789595621913, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9979170972892426, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.3529329695179833, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5894265841769222, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6226642870717343, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7892148169009874, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.537218045556801, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.033389770358633275, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.006617029650597073, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.062785854634979, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6720721589429215, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8394952505688517, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.2910684776237646, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.691841633659305, enabled: true}
champion:
  fitness: 10
  generation: 19
  genome:
    id: 1907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.102641956864029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3012287378730407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7832514352681985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11192952206804241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161554803050457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30737431242277646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7847011135386546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2173321622934528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2412444870108075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.387530081097233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2025723815562792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2976958791649873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7976497455057978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0934311893862785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.086535164816163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2341284788832008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1327452367176708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06912956359471592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2322305931179334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1918044406011834, enabled: true}
history:
  - [0, 0.38198111833057735, 0.0038598638934749683, 0.038003940177095644, 0, 9, 3, 6, 20, 0]
  - [1, 3.735869770000318, 0.09483020515124696, 0.49451452229121023, 0, 119, 8, 6, 20, 0]
  - [2, 3.735869770000318, 0.10182463465949809, 0.5118365932501192, 0, 200, 7, 6, 20, 0]
  - [3, 3.735869770000318, 0.043122055016454955, 0.37294127372284736, 0, 300, 11, 6, 20, 0]
  - [4, 3.735869770000318, 0.05389957473053759, 0.37986261074713784, 0, 400, 8, 6, 20, 0]
  - [5, 6.9583886056280155, 0.17040922525559324, 0.8069688999667552, 0, 560, 3, 6, 20, 0]
  - [6, 6.9583886056280155, 0.14917418754324627, 0.7877546324476787, 0, 657, 3, 6, 20, 0]
  - [7, 7.743132151237904, 0.24035631060084803, 1.1108818717839248, 0, 721, 4, 6, 20, 0]
  - [8, 7.743132151237904, 0.279311444746736, 1.064100606328743, 0, 800, 5, 6, 20.01, 0.01]
  - [9, 7.743132151237904, 0.251707655668272, 0.971358208908286, 0, 900, 5, 6, 20, 0]
  - [10, 8.002244892333254, 0.43041087331876765, 1.3780092217723667, 0, 1031, 2, 6, 20, 0]
  - [11, 8.002244892333254, 0.35016546757528916, 1.1867451640205378, 0, 1100, 2, 6, 20, 0]
  - [12, 8.002244892333254, 0.2659425855240616, 1.0164888006033643, 0, 1200, 4, 6, 20, 0]
  - [13, 8.002244892333254, 0.30704621442234603, 1.0213676108940668, 0, 1300, 5, 6, 20, 0]
  - [14, 8.002244892333254, 0.4037216361612988, 1.2783431695229786, 0, 1400, 4, 6, 20, 0]
  - [15, 8.002244892333254, 0.36605894493400626, 1.037682125753363, 0, 1500, 5, 6, 20, 0]
  - [16, 8.32272167401862, 0.48433452856103754, 1.4570054440811309, 0, 1658, 5, 6, 20, 0]
  - [17, 8.32272167401862, 0.5104431521201875, 1.278156788667467, 0, 1700, 6, 6, 20, 0]
  - [18, 8.32272167401862, 0.26025362693870685, 1.0271650697299008, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 0.4152273743399849, 1.4979101196082272, 0, 1907, 6, 6, 20, 0]
  - [20, 10, 0.29518471499241206, 1.363434699519411, 0, 2030, 7, 6, 20, 0]
  - [21, 10, 0.4558215947198731, 1.392462048884774, 0, 2189, 8, 6, 20, 0]
  - [22, 10, 0.4581483850482337, 1.5565805619607098, 0, 2245, 5, 6, 20, 0]
  - [23, 10, 0.6031832254517441, 1.7942602495185418, 0, 2375, 4, 6, 20, 0]
  - [24, 10, 0.5750653042104595, 1.8808253088495983, 0, 2452, 4, 6, 20, 0]
  - [25, 10, 0.6737153451714682, 1.904324289486936, 0, 2574, 6, 6, 20, 0]
  - [26, 10, 0.5062736463612102, 1.8725107308625686, 0, 2671, 7, 6, 20, 0]
  - [27, 10, 0.5393029062730896, 1.8454777806681475, 0, 2709, 4, 6, 20, 0]
  - [28, 10, 0.5947370585972593, 1.7930906532135695, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 0.34182408373613266, 1.473497120896125, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 0.5507840498902309, 1.6385165292540496, 0, 3000, 9, 6, 20, 0]
  - [31, 10, 0.4146392345012176, 1.4959921099530957, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 0.4170282859312922, 1.5223944468289698, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 0.44160562822985727, 1.4846793775264888, 0, 3326, 9, 6, 20, 0]
  - [34, 10, 0.6646043157264867, 1.7870735823182171, 0, 3407, 8, 6, 20, 0]
  - [35, 10, 0.39952080449149713, 1.4484752387039825, 0, 3509, 5, 6, 20, 0]
  - [36, 10, 0.5364978311874045, 1.6214037808441153, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 0.6910577399876775, 2.1348853362950355, 0, 3739, 7, 6, 20, 0]
  - [38, 10, 0.48566948764569917, 1.6055252178745234, 0, 3853, 6, 6, 20, 0]
  - [39, 10, 0.49715263510797947, 1.7378009079010899, 0, 3914, 8, 6, 20, 0]
  - [40, 10, 0.497715897752782, 1.4976927572851408, 0, 4025, 9, 6, 20, 0]
  - [41, 10, 0.43642636230372495, 1.564146479486781, 0, 4126, 11, 6, 20, 0]
  - [42, 10, 0.3780842799189494, 1.4692018706491696, 0, 4226, 7, 6, 20, 0]
  - [43, 10, 0.2751359321169883, 1.3515596120230668, 0, 4300, 4, 6, 20, 0]
  - [44, 10, 0.38891033794294794, 1.687623519867065, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 0.2074136670719306, 1.3323158051446113, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 0.3026514632457636, 1.377814844286663, 0, 4600, 9, 6, 20, 0]
  - [47, 10, 0.3294036066101193, 1.380125291221492, 0, 4700, 6, 6, 20, 0]
  - [48, 10, 0.5142397004517028, 1.7194498676046943, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 0.5128800122178633, 1.573911431348722, 0, 4944, 9, 6, 20, 0]
  - [50, 10, 0.9527718205672902, 2.041980104241695, 0, 5000, 9, 6, 20, 0]
  - [51, 10, 1.1617984256592377, 2.361826629233941, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 0.8503553579736968, 1.7614540003282042, 0, 5200, 3, 6, 20, 0]
  - [53, 10, 0.8471141733788646, 1.775734169185649, 0, 5300, 3, 6, 20, 0]
  - [54, 10, 0.8382641134375541, 1.772783480186476, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 0.8105010965222624, 1.7346513511369497, 0, 5500, 3, 6, 20, 0]
  - [56, 10, 0.8299182885441614, 1.8635732389218411, 0, 5600, 5, 6, 20, 0]
  - [57, 10, 0.6562326505098519, 1.7500540758189034, 0, 5700, 5, 6, 20, 0]
  - [58, 10, 2.2350797451329787, 3.5932577775567243, 0, 5800, 3, 6, 20, 0]
  - [59, 10, 0.8685366487720287, 2.250512551782181, 0, 5900, 2, 6, 20, 0]
  - [60, 10, 0.8777469072080861, 2.3030585502798053, 0, 6000, 4, 6, 20.01, 0.01]
  - [61, 10, 1.031770330611056, 1.8010095322190036, 0, 6100, 4, 6, 20, 0]
  - [62, 10, 1.049195583829562, 1.8080686837711644, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 0.9133509076758664, 1.811058854582374, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 1.5845134920670143, 2.655574850231021, 0, 6400, 7, 6, 20, 0]
  - [65, 10, 0.9877820972027803, 1.9276253535495842, 0, 6500, 3, 6, 20, 0]
  - [66, 10, 1.400143323525781, 2.506929272546926, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.3427224809271296, 2.230819362749792, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 1.2888535016179736, 2.0561800931477405, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 1.5653686933478514, 2.408747370001224, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 1.7621806581896595, 2.936838718554215, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.5059035464909198, 2.5312435197648826, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 1.363585266164072, 2.239169358128853, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.0250699032580541, 2.0867854931592436, 0, 7300, 10, 6, 20, 0]
  - [74, 10, 1.6018874863430173, 2.4060321880065674, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 1.4455432734587805, 2.4892176130386603, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.7206189141166826, 2.340807984896784, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 1.6811076015100186, 2.3303066202237033, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 1.5972828430121655, 2.3780540669847756, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 2.0037356629767067, 2.566224720970824, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 1.3396358836392543, 2.202447115295279, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.565562720871581, 2.4108464214140257, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 1.9089628904950902, 2.5930287784196366, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 1.6540756235124825, 2.6479494432378727, 0, 8300, 9, 6, 20, 0]
  - [84, 10, 1.718025456139481, 2.5108080222505724, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 1.4168473603558442, 2.356315488197642, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 1.7333377266722096, 2.5956773125352868, 0, 8600, 9, 6, 20, 0]
  - [87, 10, 0.9440562031284937, 2.0512928659253595, 0, 8700, 13, 6, 20, 0]
  - [88, 10, 1.3616835094135695, 2.064478672692346, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 1.5737382441026844, 2.418688834364684, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 1.318246770286928, 2.240509698272909, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.1724881923333001, 2.147761128175138, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 1.4558006014673013, 2.471937543391571, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 1.2799698729548903, 2.432600362532431, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 1.2809064369329684, 2.169389416045664, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 1.2445047157753977, 2.1684755491992758, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 1.4752128205586086, 2.319179523235408, 0, 9600, 8, 6, 20.01, 0.01]
  - [97, 10, 1.7897518125519756, 2.5013935165626493, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 1.4489673580765154, 2.435648405719846, 0, 9800, 11, 6, 20, 0]
  - [99, 10, 1.0658357969156138, 2.2910216335148315, 0, 9900, 10, 6, 20, 0]
# checksum fnv1a64 c5b14c991a51fa5e
