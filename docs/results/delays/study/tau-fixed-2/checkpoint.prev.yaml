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

rng: 13243186167944346462 18222433247708636532 5323240881016930955 18409533553869175478 9639440024889593980 1043035086132267514 13150841084083531330 3752593014924866682 14032463911316381278 3987739369736331516 14729832498106668386 15340583840601193708 13192071601056882383 12063063803844213664 17792169865548121616 13289148432850205828 8373195170233076556 16921767142754629908 3793656513278712265 14567403773397566950 1493913225281991132 4904009393851938982 912612331748522880 10483002005467556065 5007355383970472873 16479011171799462115 11207206460893696432 7816899606541028066 18387676340274477475 12396010133029396125 8095107284234406954 15583386508441841067 6840943001533841792 15289698516134790740 5136083178312553206 3680609396371240694 13465162060697898207 12924199128875798494 7933846342594234819 10349884847769867950 12609062990334051241 16886773516894895583 15852434926268675910 1513727477057595444 3665086718099438584 14769239928131900422 11858802215512889486 5754829090755367845 3484577497093199728 9816985956340872032 7490802612346535397 3581104597091452742 16034515250026716029 14487906635828349681 4802587896351386189 4397092431706517400 16780101156972165235 4107391337455312782 10281706896844969706 8150213353996699126 6548596274347820593 8003443742111861603 4684326627289613821 7926567262014407399 4993616870409359554 8301253751548665208 5025024684404137882 15686465273872336979 3823521261794279859 3975182927910573145 12845262521331003656 18265466334220811104 15618522100002222449 298437872501342136 8598167515481793503 4561259474458826392 11074266423579923951 5465806700291067034 5206188467559832136 14699191768523363330 10835840001740280517 15763300277704473483 16869158659949973338 14107525171673368994 3171538871392251030 3703494866317896012 3555408378590909929 424224698099991929 15179549227921433142 14447342850429438751 18212440362424580310 7064083073735307415 8314045422377308272 11121254531930612898 1165892469272806682 11017011740485395690 4802199071915572145 17685903239962020634 10152533749838851316 16292819283734016128 17518157163100006134 4284556189774654445 8639815999202659756 8825626793980580500 8248978720673112840 3602581006805905559 1934872958245591900 18186451312603796946 788005051526458026 2254752393443191607 15358922895521299164 11889222207773897222 17030683995437245533 16666586898096346457 1148164902163104165 9800285157293350557 6592108908013394963 10522941699374598822 9797503514940680614 11259596942352047396 9604115531221623918 6032833205481307284 16200108136180864626 9550776937612046562 13905286275116979182 1229933743558578767 3061786293074036662 2439345357173331996 3529008504061767706 7480979906100004547 11209483287757358358 14769718378498703477 4002342561072967186 1697237962498226233 391134075603592522 16624016622460197599 12908837834335632027 6652104666744724830 11637423944178888464 829040473290258262 7640523944113485502 1245293643669947480 10910827158459690556 13646993244086820935 12540820444627654356 2025543581786858947 9062915853521570384 3704931710731584450 13799116393463988375 14482331744087107074 17514843478671439955 5187816002589982732 9192064975680846763 10031472530312664308 8203748861088988025 16573450766291693235 1094971538376221330 8727372816564984622 4084594748587658889 4370284264581897531 6869054349633959055 3685523567152501949 547339766652824649 7966141467451092470 17787403803143787611 4482438826381385216 7334566847597174922 16619631882373979432 11373209286160211735 11322030079500016800 3712055609687883031 245932055754958925 13337039975217880864 18359725019162795898 473953714063928441 14235965094187202244 18079031916058702336 7390021181621952508 4576761148809955134 11906425378642259885 15563825157379406448 3583821524807347336 18243160112862481733 12039562923038498864 2146827155707634614 10272492814625278271 14869039468709703408 4675918045692633834 16413160121518448834 12800897459655806543 9217339750241895345 14129757698326403630 11712811919618705180 10078445135932216541 9686066120886634909 3885984461024263274 7598300553537842224 14664307619959018793 9030531301621220797 3665003390331503318 12961060809129039006 4112165656439101251 9647130810337536951 5422927868703624787 13978147015559357238 3502618504993571341 12165388909514637205 6382281441295162087 6074194630424639901 4629293010751051025 8849603349808512822 5240511424469932577 8774632983427593842 9438835560568877798 3864063021155698968 11245801935066969940 11967923519428060098 16780332060873715684 9335440214598983501 13623848598747869941 3748070282708095111 13513617730111555287 2138350548802182188 9194025274250643164 2504293947885733918 12932336981652605257 617234861897720888 9187070970668840427 13416592518780881973 2590169678300527550 7001969606274793054 18380865907449696674 4839336494433776301 15293133183940868729 2299765250976886617 8627894110702846273 13909023096645906517 4041744293612712314 4680749118711787830 14755033040494396848 7633697850145432272 6965633225575554260 18077071837417629546 10402318402644497992 17558309705466315041 1089587987469895840 17349903480991643811 916483633334571110 5354757163630029385 3033007402953866555 9170204364425813667 3085623627168722132 3474714719163122195 16712540571279888734 7885443295976301469 12733266430240279668 6062241171590940689 12569352284490862092 11809323966548464689 17438894418320271894 13192121978593163112 15121724315309849046 14419147127803318488 18029847293659019953 1395428885206492586 10338720448835665591 8010696659720924471 8310817599655715093 7173033226346713241 5623331173176088085 12766747436566871250 10531566639214970748 10724452365080258861 5924341833077471601 17688503177701333075 6105132424716058638 3368514738169239195 333627039779962176 9919031321584917118 6513002362048967697 298748727449859051 17232877373896717422 4965694732189076637 10242472529628193613 8583684356934326203 1078658990203960100 5955050332233362412 18106701298617022102 4235697446890080065 6792226423246497418 6847827423222034629 232780867752653352 12424240625454432572 14361718226768361451 10003973875770222970 15543383213213947658 1070370192699141069 6453694003857238922 17311530492961315688 3103186209189413319 16553397712873023825 29692758540065932 356045691092721785 3708515440236551099 11805996915067965686 10593466276384587893 6438570136600212487 65016329559271476 7677063785236812231 14484176144075244126 12566494068345973413 9402963667586503452 116
next_genome_id: 10000
next_species_id: 195
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 14, 30], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 12, 26], [4, 13, 28], [9, 8, 21], [10, 5, 23], [11, 7, 25], [12, 8, 27], [13, 5, 29], [14, 5, 31]]
  splits: [[0, 5, 10], [2, 5, 14], [3, 8, 9], [4, 5, 13], [4, 7, 11], [4, 8, 12]]
genomes:
  - id: 9900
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4941470730229078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6871383941352736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2997502029675021, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.716278274802524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9459550601365567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5235883065826512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5073314508688249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.200258452284557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.82842918578403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9797264316262867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3467478029398872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.284133834899168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.009094250479086852, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8003158206712024, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7646663642048592, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9368344711780994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.601095969440297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7833442006864708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4247044756606617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20400094294195958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0837038357685953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31971667877529253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7176284867885693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3414053334167655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5400117791404733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18555376167060822, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4007632485467756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24039366609715962, enabled: true}
  - id: 9903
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7034344585192477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9368344711780994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9362199885372764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.605737236182007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7146192964717537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2882952363675575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4154936605975839, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31971667877529253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.754446018059682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8396096763851458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8895343439032573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.051025757801794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3715742032975793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.163263985884129, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8171044032838608, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0378433903665236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9685519787084176, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3820599744242673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.8693250924925255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5402287801479067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.883404382025632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23807152570156986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.542851032283437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9331400668340255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0006591035505308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0485445286453374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0197323959479787, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9947525491839264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.217605943722316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7813370864722816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7338628750028846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.601095969440297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9696166220633868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7746145793922645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.300129997007846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1563696770319304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2605831905217076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0837038357685953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9458881248922238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3414053334167655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8232567752342552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6652100340656921, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.7777484724109938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.058191135152419526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4007632485467756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5457838702698378, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3209133675647622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4352325145523532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6273177263334948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08125916575191983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.542851032283437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0006591035505308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0485445286453374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.284133834899168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.8455595190537486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1263347666987444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5424163551830476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.081186001396452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7302752353490134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0040354914530787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3358038842459723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.12747610384028, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7832381450511348, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1286545423419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8371804755536019, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1921367243709984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0026466740789503618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8175607374918299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8321198377727352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17481139641435173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9533667859259096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2923699852889516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0499102941128626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.628327563120582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.224397987192427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.094107631928123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1675512861860837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6134931236303363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5506101475771965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3732922730752555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1007295715609424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2486386664073077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7482325778093268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6628025502213197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0561057316342364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2488179840301883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.400371712889911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.378926875764589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0872357253237284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2824717881763106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6120123186850597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.305983064251996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7200977620105067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4894466534480829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5084946804586905, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2020083340180396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0502496824373244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8731589725084028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9821313615387561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7533490739533584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.6242388123306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3336789206421447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5038987711127862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2902625404453778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5337011673341774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5018349793033727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3213090105452905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29889862281544377, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1917706953540037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.782443421114753, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13069838090740477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.065519995393977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8111368882240584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5430258407680926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3481236910282828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0278247921302812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.160827513575463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5766002813069266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.291949809287205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.913692496515292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8294721364475652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4842259136718634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27987588021528653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6702382454958469, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3121490677545378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.004833631494011836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7448909528894132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1214427216151176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.0553036489203906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3137771428037287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5966152195596766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.438703023416759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5759485977696133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8283575015667874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9883449083393119, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20331496316606995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7945803061978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9402903427528269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6178583654222273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7160687014529301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2900232180422573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.198760822463195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23402096494592228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4107618322505084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37928835652904147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41720318475296714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6411471154834866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3215940437892344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9439967784942978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7731524000954635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.028419866516185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5457808401911337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7115654172085244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1094539321527064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1347719750208822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0283409518974624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8783501584319798, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8182443433563504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.803378201061899, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8342481122818612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18849054252069153, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17844247736254182, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8160551974161498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08136022157276757, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9584215719982145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.933899922800811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.302559188260123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8829237028341721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6653056349917885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4908896902645592, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3858405375029679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03122228475451852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05177975691775938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3067130019439763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6264328675352469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5100572422656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.675822665095543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7091496636244422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21312030279303062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5870919255813656, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.676237842808237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.064794801857066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023109847975406828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.636312723797756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0582177755012316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4255193935764361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4386733697735876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8807886687659296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.304135878266803, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.520937704868006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.117999784215117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22890753706644318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4545714233065361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0306458600775437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8357788955980885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.227169116704222, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11816964126951512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.137243311319726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3489131695571712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1590516116896175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37258590195098007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24055813910092527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25521617860222334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.58892875202032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4496233909866936, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9671300756173487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10971512940344774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7640811528075915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.598878446415404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.340801001174682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5825292297725879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2472865989637505, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.515547809585185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.024385665279583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7474751885625379, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.165213834396835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43464496284966914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3893943291329762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5109342092607787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49442244429598303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2318718670568067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33500715479772225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20155877637001263, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9513157116221034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8849928685416577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9278859032311257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.10035683308274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6940932384751958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1784673021924112, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6444814779443195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.020544676349928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.70789685200151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7036711596128629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3070799759718827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8874699580786041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5787038104896687, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 14, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: false}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6122772854386582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1202714447757085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.388642442726342, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5846194492054342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8836852510621187, enabled: true}
      - {innovation: 30, source: 2, target: 14, weight: 1, enabled: true}
      - {innovation: 31, source: 14, target: 5, weight: -2.439746935606486, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7426081949295815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4786676469697966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14859046022397882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35331194840262725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.591816526076527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.941933861564354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2293742109865582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -5.1052717031781105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2642067137164652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.716228780374476, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7915253779234708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0909820579432528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13642163489266168, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4249791334660835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.635052383168155, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.309743264777375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7560610717843605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6202836668460141, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6336900104102035, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.367918044261737, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061236049234584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.032898822807393174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4834064183566098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9736951767441586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3372999616572743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.536562049965829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9549230055132143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1054966654167742, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.7341440965050534, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40701362038742217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6388056990476385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6809319159592574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5756390724685514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.310138698088045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7687400227959365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37255459086654863, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.461681961465208, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.305056772227373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.04640206766749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.543301482300253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6947049899711433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571265808296544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.783984316017105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9460784260461584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.751651930396393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7491053217043695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0725905461880247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6461863826148582, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8473339511868145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2849835969264407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16293414845275933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3200052451100558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.298019567340708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6735665556511157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.054557111273719774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.412987001428176, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1829735935397585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5317656188667932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4615534617645821, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0109424862644103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04039647944313107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9252722594311138, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3406253416503453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5503069438298152, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4972876251805936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3923168674113193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9233998107255488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8215926877222526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1455233366530293, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.016129536042097964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.148689437222434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4082236857125008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7376064894052203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8400226794495487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7195865456723864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.283106955483458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7129624687990197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4947397222103223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6148233796251722, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46531483633581505, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3222478915623066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.44319910883162, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6988592321373663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8771427736868661, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17813965767519147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.189435176508407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20649742785807962, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14461470705361434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5406361205277417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27914847982505653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19497631010022132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04643587954715622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1515394006514357, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9952173641343185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2898353399862796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.909784001036352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1151153502505022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0647472947812013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4531001885483394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3557723205187542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.278683658096039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.556101636687079, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7994589674765218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9489448955465439, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5642433561970859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7754326904658786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5265474674554558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9574918331684437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.926587129078687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46156146854026847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7403377003506473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7563115772702738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061236049234584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.048896303621206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.032898822807393174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14415741277694977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.893811827583809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.779043311105449, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07269195873363954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4482976503415883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7754086242125875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.765790303103828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.8273531843085, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.046492174813148934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5642433561970859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5365705039449444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2567113466488338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7754326904658786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0229364882851444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17772684218197088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9574918331684437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7847117166278459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.926587129078687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46236334082578395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.1511812500313106, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.453248076953855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.736577627806375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.294121924547801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5435054579966425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6654438080330514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16569363018803357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3215455143452025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.058345417610931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.94977250671524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6304909359683759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9450743534258897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23192585768111357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1333710710560605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2432333888228952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0111247016709424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5183853722768896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.817632589131284, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.366606713490378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3091490579023364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0391554780922505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.076032271082927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.916619010273578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4665061271092883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.940797190791847, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2294398689370688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.879273052646311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.295345404740612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6304909359683759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18472897701080737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2679999173429826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0111247016709424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0563674807892647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.55210699292922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.666645848447338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.076032271082927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.916619010273578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4665061271092883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3412703226137135, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2156245250472937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.961315006213731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.435132288196509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5555262036422768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3653374256142755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20302218200721683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2679999173429826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6186718467684575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0111247016709424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6896055403761141, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3679690973751981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.41195867823662047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.601781098209562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3433526093484383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1710954127788621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3761925689125791, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.453248076953855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -6.010435076401153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.294121924547801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.50061391851172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3739886932006353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9645089915915881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.447902101107363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23673046885855598, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5968659003654991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.959020935159188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.397666773629903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09369915934729343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15334455880271314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.961315006213731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.785890513775325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5781933154442096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7231601820041256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23192585768111357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2679999173429826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6142940380153594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4252766624743214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3679690973751981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.41195867823662047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9628558672801686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.073211923622835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13047925118406822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16256958260116683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3761925689125791, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.678068370169376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.339407394019366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9191416260220837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1447138821825265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6247358254499744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8716836731352262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5435054579966425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8102614020803731, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4159360576051658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9282781856619047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6654438080330514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16569363018803357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.392426802310707, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7161925482025967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.961315006213731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.713305069245844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5555262036422768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.611292308322697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.036635222292994735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.56735473677427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1107129691598043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0111247016709424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7642918364296584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7033121463362608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5317176214306705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.601781098209562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.916619010273578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4665061271092883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2681200893062651, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3761925689125791, enabled: true}
  - id: 9966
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4384516487475958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5666346460978631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.610402634217908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.043099841105507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.420916471441014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0563674807892647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0163935410953564, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5055334632666089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.668044345588632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.397666773629903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.017316777601168454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7602680782740913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -6.010822175599947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.736577627806375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.043099841105507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8299883716615126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9700167980975265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.420916471441014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0563674807892647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6651146128143623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5849479249380899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6654438080330514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16569363018803357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21096580755615824, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7602680782740913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.961315006213731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.734251575841391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6304909359683759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.833868607284678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093558832910258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.56735473677427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2432333888228952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.420916471441014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.142135082783921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3679690973751981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05973247700186818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.601781098209562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.916619010273578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5830030922067069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2681200893062651, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.815806199926564, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0006478302046202256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.268661639463727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3796601569980593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6601936390082388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6043566617274154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8503364153897457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23181785503939917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14483471974106288, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.824749839317808, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8358926697272311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.270628125122616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0366029600554265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.802242229977568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7939335134607606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5921775609864914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6616985724801365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.664289987007121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3683632543732736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21349781367724951, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616034282451285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8786170036344728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.583433527298606, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7625247336440406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4253259262816199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2613414309755515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9745862839527584, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6601936390082388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.780483711245145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23181785503939917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5228509747467553, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.091070817731387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6199005252150593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.107988357998557, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5320382666585914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7794937321021225, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6601936390082388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18276215601568668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2928176620004829, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18710300456536041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23181785503939917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6083373708107267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5228509747467553, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.982825947902131, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.203968167152363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.107988357998557, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7923810751264226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0243027203015924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.802242229977568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7939335134607606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5921775609864914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7531528346570875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1676232758418825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3683632543732736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.864455079390866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3493348373069962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08727969143559766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3907092031047701, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28680734127831764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7625247336440406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10396817448705009, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5668551516166542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9745862839527584, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6487049370817077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5384302793473799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06989838942585153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39281279324928464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2283789791811595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9664753319301291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.302927624790878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.78663545132754, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8358926697272311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.741253246356163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.802242229977568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5921775609864914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6616985724801365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.664289987007121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21349781367724951, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.858515224778776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08727969143559766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.3129952245241587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.583433527298606, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7625247336440406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4253259262816199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2613414309755515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9745862839527584, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.16233666015937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2064584348876706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46989752038775406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11711166842156473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9735623754753504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1584254356519954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0043519698353798, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8358926697272311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0366029600554265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.802242229977568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33115280092059385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09703139378171144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5921775609864914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6616985724801365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.664289987007121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44208842168565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21349781367724951, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08727969143559766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.405940400067824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.583433527298606, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.040565520214437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4253259262816199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2613414309755515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9745862839527584, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6669370636530287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9529958739374855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.753057154151273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3678416742775403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23181785503939917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6667718335220814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1813047979107156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.203968167152363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.924095052882123, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6837446341105546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6000599178217185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3896053821740534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7322846926748161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03331347292894238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5228509747467553, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.598257604737153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7146700634982723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.203968167152363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.107988357998557, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.557920154392791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.831565310457229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41845414992418334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41941997834442774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9131473125792327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23181785503939917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.537605092431966, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1653985372374056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.508194581857734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.197051928560936, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.086280302707981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8520383646912608, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8753899592244063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.321906094430328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0366029600554265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.802242229977568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3301116974506977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5921775609864914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6616985724801365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06361876803905686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3683632543732736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.053279571008431115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.366515301023503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08727969143559766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.405940400067824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.583433527298606, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3225017636866645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4253259262816199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1523381445584295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9745862839527584, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5711205319336328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7333860034693087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15695906981061797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7162289070660055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5742422605963101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.355663285496606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2569054586532875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5488328422246558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0826210184166472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5563555389977888, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0449571663751, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.134088388173505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8915781278851302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5165182890245767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5512822505783492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5693279576847515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5450963707562084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18163385634013768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3450816263064747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7770932537415114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0894294963687479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47711204785763006, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.541961547183369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09505407243515662, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.261457526094167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.188994148066008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5226409938989172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.108248335438413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8966528056623317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5331832898515019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4284340469166978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29808795803432, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3174518785418314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09846229771804071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2494074777306912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7024229060930349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2075517690712405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43927329599109044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.975719619598891, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1663752366173526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0630595871584174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.26165018836318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4860863986623334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16702183560946926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16047957693659426, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6199008443984104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1072654729537702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0679033810737697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8827410367112654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4376458106801986, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.756570252284582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8522620740220164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5187571143206573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7975770051001118, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0081893743262684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3727475036627141, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0386730814111385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5065278983334148, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8043521891986494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0767943917502045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5538668342497326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7906285345097839, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0483017879769823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4232919706120303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.305610729534159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012564504042407637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4782802313454381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.403151541906667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3661326191158034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2862533442884255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.104994002862996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1193852769039832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16670128882650115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2360980453288186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2723313021629006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.02740152297130838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2572966242157753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4989112425508612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.8633400196512744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -6.079709380941475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8026287225922818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0612869205031648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2404056685038884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.702471506468547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6954577063951863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9204952030844833, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6289011132929945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10421548734899114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9723891643206795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1949048581468285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46106410609037196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0074455807603009, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.47740866346408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1598859617586101, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.244335628048816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7853168804919144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3109823513771128, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3027903408507542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.2780959806262473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5880493955656545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.9530205754408865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
species:
  - id: 93
    best_fitness: 10
    last_improved: 64
    created: 58
    members: [9900, 9901, 9904]
    representative:
      id: 9803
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
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.605341646963953, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6273177263334948, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4576155582802855, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.18812279312046915, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.22145815977460814, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8970295207238168, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7576909510811696, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2670613373503947, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6757954698207613, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.955326946883136, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8926234619007498, enabled: true}
  - id: 155
    best_fitness: 10
    last_improved: 89
    created: 84
    members: [9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954]
    representative:
      id: 9822
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.188565561636936, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.506637880847488, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.7044188455199936, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5382665019369659, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.602354955804397, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.310226396025802, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8612016873087303, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.35547212701583, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.616629943375051, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.701714608485438, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5778156066084401, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.48350321004803676, enabled: true}
  - id: 158
    best_fitness: 10
    last_improved: 89
    created: 87
    members: [9955, 9956, 9957]
    representative:
      id: 9831
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9172048944516615, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5642433561970859, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9029466227127032, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.061236049234584, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7754326904658786, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.032898822807393174, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.870493563501655, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.46183985535267347, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.1586276792528043, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4226960060693041, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.7831311240110757, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5295534811740384, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.0718527721738025, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.294888208126421, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5034392953369113, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.30496349692723, enabled: true}
  - id: 169
    best_fitness: 10
    last_improved: 92
    created: 91
    members: [9958, 9959, 9960, 9961, 9962, 9963, 9965, 9967, 9968]
    representative:
      id: 9880
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.07254684733632888, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.961315006213731, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -5.435132288196509, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6304909359683759, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.3832614348927885, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.061581135648217, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.23192585768111357, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.812900045727325, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.2432333888228952, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.154393518196777, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3679690973751981, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.41195867823662047, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.095178735644171, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.4496115479656626, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.916619010273578, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0355126614254342, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3761925689125791, enabled: true}
  - id: 179
    best_fitness: 10
    last_improved: 97
    created: 95
    members: [9969, 9972, 9973, 9974, 9975, 9977, 9979, 9980, 9981]
    representative:
      id: 9823
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.564834442920305, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.4660951393199615, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.2288931269005436, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.3516083832450283, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.08886951236727297, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.16243909500321174, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.664289987007121, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6290617306900568, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8612016873087303, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.48127866852293844, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.0912690982605096, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5721198490205959, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6393131459780506, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.07108007234414, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0480116292318602, enabled: true}
  - id: 182
    best_fitness: 10
    last_improved: 97
    created: 96
    members: [9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9850
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1768526090818049, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.277235930007169, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.275403172786771, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3367161568492395, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8000739492446058, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.94707219854381, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.094332372025689, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2229206193981589, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4199835768545142, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.1379935674230754, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3318451870908325, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3692497344153516, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.26475394894773835, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.3453835932908325, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5393604742375384, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7653659576849345, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.671350707455136, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.36221078231655324, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.804017470941081, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.30177165770259706, enabled: true}
  - id: 186
    best_fitness: 2.942393091179363
    last_improved: 97
    created: 97
    members: [9902, 9903, 9905, 9906]
    representative:
      id: 9856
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
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2774427940144874, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.9368344711780994, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.363832591257023, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.6400831616413343, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7822906787183788, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5073314508688249, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.33786943672138947, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.200258452284557, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.17894766624465647, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.31971667877529253, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.859839240786994, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7573464812100037, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8609173151493323, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.794792746895466, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5410081945126333, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.440928207681953, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.5957233477966213, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.774817899025037, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.096203466331077, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2130931786405466, enabled: true}
  - id: 191
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9943]
    representative:
      id: 9943
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.41015092199500336, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.170212730268973, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.439746935606486, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2985065754648357, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.061236049234584, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9174129806501856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.032898822807393174, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4834064183566098, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2058680284405994, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.9736951767441586, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3372999616572743, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.274561152907855, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.15895107331530967, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.536562049965829, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.9549230055132143, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1054966654167742, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.579805134578727, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2057293663869793, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 4.66939926790054, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.7341440965050534, enabled: true}
  - id: 192
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9964, 9966]
    representative:
      id: 9964
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5885789098558403, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.678068370169376, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.339407394019366, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.9191416260220837, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.1447138821825265, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6247358254499744, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4769147694227193, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.696121206367212, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8716836731352262, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5435054579966425, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0795704372858639, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8102614020803731, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4159360576051658, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.698456551160032, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7121712637541615, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9282781856619047, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.6654438080330514, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.16569363018803357, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5735558507154644, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.392426802310707, enabled: true}
  - id: 193
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9970]
    representative:
      id: 9970
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.733630758219039, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.0006478302046202256, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.268661639463727, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.3796601569980593, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6137867389512839, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6601936390082388, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5263080410885806, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6043566617274154, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8503364153897457, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.665085691582664, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.23181785503939917, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.6418667167470464, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6123615311459694, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8937582846195913, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.180234968872323, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.14483471974106288, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.7730839635471214, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.9384757290580423, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.824749839317808, enabled: true}
  - id: 194
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9971, 9976, 9978, 9982]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8358926697272311, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.270628125122616, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0366029600554265, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.802242229977568, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7939335134607606, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8219997326288608, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5921775609864914, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6616985724801365, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.664289987007121, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3683632543732736, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.21349781367724951, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.60217243684707, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5616034282451285, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.9168910686181317, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8786170036344728, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.583433527298606, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.7625247336440406, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4253259262816199, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.2613414309755515, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9745862839527584, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 321
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5408676367459431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.664296269532112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0626388991219819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48180403743286515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.648578191982244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0737383302177301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7682251425238467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40449307353511266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4948222782266831, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.021079785028367992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15598348118321503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49544176626193814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5372554865549292, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.743357616341322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.668817854206531, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25940938996634477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2541816124642147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5492067448027753, enabled: true}
history:
  - [0, 2.7865763513102038, 0.047156231323567735, 0.3045554167932727, 0, 85, 5, 6, 20, 0]
  - [1, 2.7865763513102038, 0.06304846725192678, 0.33880685628967705, 0, 100, 6, 6, 20, 0]
  - [2, 9.945800476366475, 0.1425642052523575, 1.0295492830327322, 0, 282, 7, 6, 20, 0]
  - [3, 10, 1.0163495805019571, 2.6741791586769983, 0, 321, 3, 6, 20, 0]
  - [4, 10, 0.8286456218020082, 2.3758372679350566, 0, 452, 2, 6, 20, 0]
  - [5, 10, 0.33213433552461835, 1.255713915569383, 0, 500, 2, 6, 20, 0]
  - [6, 10, 0.3384683184754311, 1.3282807212132617, 0, 600, 4, 6, 20, 0]
  - [7, 10, 0.5752773688736961, 1.7015991018473644, 0, 700, 1, 6, 20, 0]
  - [8, 10, 0.6751908235054593, 2.086586662675819, 0, 800, 4, 6, 20, 0]
  - [9, 10, 0.7413867868228404, 2.1321404087548763, 0, 900, 5, 6, 20, 0]
  - [10, 10, 0.5619767164850414, 1.7765186464909704, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 0.8214034543140996, 2.0725257251491875, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 1.5562668708047556, 2.608570956385549, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 1.1877049135930264, 2.5195653411817385, 0, 1300, 4, 6, 20, 0]
  - [14, 10, 0.8898561941923951, 2.286674495193027, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 1.053014100399558, 2.474286368443072, 0, 1500, 7, 6, 20.01, 0.01]
  - [16, 10, 1.1375288883765555, 2.4791911896334575, 0, 1600, 4, 6, 20.01, 0.01]
  - [17, 10, 0.9803133142237767, 2.573372604338265, 0, 1709, 7, 6, 20, 0]
  - [18, 10, 1.6142072807436267, 3.2661704439887735, 0, 1809, 8, 6, 20, 0]
  - [19, 10, 1.6606688631867783, 3.1669701515740916, 0, 1926, 11, 6, 20, 0]
  - [20, 10, 2.2604381156215863, 3.4184184348284123, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 1.7009118128980356, 3.058842505941808, 0, 2100, 4, 6, 20, 0]
  - [22, 10, 1.5331084585449732, 2.967067513866474, 0, 2200, 4, 6, 20, 0]
  - [23, 10, 1.4351761793504962, 2.766273722215083, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 0.9375283369558849, 2.293111938859893, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.253747584401446, 2.7759704932912306, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 1.1640399396477896, 2.6768069902798524, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 1.424170280374764, 2.9854363902567047, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.2976761966573305, 2.8934670759925205, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 1.1359216505446788, 2.4941945252040805, 0, 2900, 11, 6, 20, 0]
  - [30, 10, 1.677192588555194, 3.0677456911469525, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.4432309886228634, 2.838735697259682, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.5879182056399421, 2.9912158489956413, 0, 3200, 2, 6, 20, 0]
  - [33, 10, 1.264279669292617, 2.8542947815840183, 0, 3300, 4, 6, 20, 0]
  - [34, 10, 1.281735024728245, 2.6239711490416036, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.3393010413212665, 2.965040047488128, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 1.6853314171566935, 3.2633285682341295, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 2.0516625142119924, 3.4717952970880392, 0, 3700, 3, 6, 20, 0]
  - [38, 10, 0.8454359855599799, 2.324727824144129, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 1.141939107475737, 2.7534413750472613, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.3174359494841639, 2.7717154767939305, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 2.2538218658714033, 3.4272539064379695, 0, 4100, 5, 6, 20, 0]
  - [42, 10, 1.4717237542892052, 3.0687612080230178, 0, 4200, 4, 6, 20, 0]
  - [43, 10, 1.9565918170812386, 3.3752734949444387, 0, 4300, 4, 6, 20, 0]
  - [44, 10, 1.7651962493241544, 3.3711078490894164, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 1.713996087763513, 3.347017592187494, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 1.2225769039830583, 2.5953027903200137, 0, 4600, 4, 6, 20, 0]
  - [47, 10, 1.3362377553262939, 2.910553695863857, 0, 4700, 4, 6, 20, 0]
  - [48, 10, 0.9937013040807946, 2.512666528859187, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 1.010451400088475, 2.4506889226002535, 0, 4900, 5, 6, 20, 0]
  - [50, 10, 1.1667451703410807, 2.6480985238214854, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 1.327076391003046, 2.9726474724162286, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 1.595084027600924, 3.0295800168428917, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 1.7754945116337566, 2.8975379189537804, 0, 5300, 5, 6, 20, 0]
  - [54, 10, 1.3048247877112462, 2.729002919149027, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 1.4956948479155463, 3.0567801705682203, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 1.9680337623924016, 3.211585014204671, 0, 5600, 4, 6, 20, 0]
  - [57, 10, 1.6580374176741843, 3.334780414544354, 0, 5700, 4, 6, 20, 0]
  - [58, 10, 1.3379525795548408, 2.753041923328077, 0, 5800, 6, 6, 20.01, 0.01]
  - [59, 10, 1.0641769214227665, 2.3550029240654116, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 1.2298098343341346, 2.631052356801763, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 1.6916796337920386, 3.252702125803432, 0, 6100, 8, 6, 20.01, 0.01]
  - [62, 10, 1.7728274968821867, 3.2160076875121524, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.5265393671323404, 2.917395960597853, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 2.5323080491300702, 3.5331086008451704, 0, 6400, 4, 6, 20, 0]
  - [65, 10, 1.9148729969871636, 3.2987484516112273, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 2.03112293840321, 3.241694003107313, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.4848582388451168, 2.9287444147949304, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 1.426595985685392, 2.9281861203995674, 0, 6800, 6, 6, 20, 0]
  - [69, 10, 1.5441740261567998, 3.014668068520779, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 1.7484244257411317, 3.139501167147533, 0, 7000, 8, 6, 20.01, 0.01]
  - [71, 10, 2.5806243020108854, 3.7744483043719073, 0, 7106, 5, 6, 20, 0]
  - [72, 10, 1.8562139200171939, 3.3554588515972537, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 2.048137762768086, 3.420034052191931, 0, 7300, 11, 6, 20, 0]
  - [74, 10, 1.8201533444074094, 3.339878723155136, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 2.8459872579370877, 3.9633234329880054, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 2.09926856259183, 3.4713505285091366, 0, 7600, 9, 6, 20, 0]
  - [77, 10, 1.6367640370835062, 3.2523629841698294, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 2.4612962584918416, 3.6037535732324693, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 1.6486714956191582, 3.141476746470794, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 1.937263231553608, 3.3004227595607123, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 1.6329144032078298, 2.978111038276353, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 1.814069274742787, 3.028615457239869, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 1.9145096496634895, 3.1295996455007455, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 1.737279168518566, 2.7808721095321642, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 1.937288128281858, 3.260422448747107, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 1.9221051040577175, 3.3750088692309133, 0, 8600, 5, 6, 20, 0]
  - [87, 10, 1.5557468195827027, 2.8336964402972087, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 1.8578027627649383, 2.980312959920252, 0, 8800, 5, 6, 20, 0]
  - [89, 10, 2.134475851255296, 3.254825139856945, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 2.8100434679236583, 3.6274279024889045, 0, 9000, 10, 6, 20, 0]
  - [91, 10, 1.6518885839724597, 2.797951669275881, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 1.8754854472117939, 2.9933130200698415, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.876970347814623, 3.318980541250017, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 1.807594968122811, 3.2899782623293947, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 1.6031630745886327, 3.0238323112014256, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.8620358660084426, 3.1276237686575192, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 1.693264824857951, 3.281957844678331, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 1.9794049769849715, 3.5582263129227862, 0, 9812, 9, 6, 20, 0]
# checksum fnv1a64 82df90cb65c81b4a
