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

rng: 6592997376868255015 4670851339050209967 5298686934323565316 4228898092641499306 7885389049677606950 17100460813849293831 7424156652395174285 5665428234079689194 419681192507021016 15549863289113039964 10747876574089030935 2018385769104827838 9056808647803289677 16686941741651083866 13897311665286949387 4436363151959347456 3909907244348691318 1016685625389545151 14614550951588687379 17759044598649799888 12256127840529013904 3863331179756200994 2680948922294839299 5792583452466847208 11566460417567443461 14247944229923652119 4131739319684473021 866958907694838260 16788823178809678917 13747846505552526187 119097712728958630 6741239792418453833 17348592239323483781 10041930190934729359 9585149522479208853 4166365511563623200 15550327113722734220 14633450764617604834 15551045750360664989 1851196751022200355 18232707167776942143 8886453392944011046 17675863309934958581 4420444886736096183 16204786430815468428 13860399302553274796 12979002668946330623 9786772420804477685 15445610805234497137 11517949960190554247 9187191911213226402 13874426789068603923 15386580064929067909 164527346189575760 1363083529794758407 8459369908844654655 14534890849421939969 6073421072774821917 1143444885930790560 6837283882485446998 976840936607900312 7739444004175532423 11744142428880862873 8903043349020651170 14443506159129939903 2952168466899999395 10380230066532980118 13079849098863979397 5659996026411957444 13027401821433405319 2933174774862354669 1724771526180252407 4800875970644322496 7291288114125245509 12026744448536250659 4222720967436154830 16083321664623234797 3400214607774391826 8058690298943657288 14051348491827027431 3024000728736432068 10297797837092140820 13592798859989737250 11040098484114549133 276184133194067285 8347991267392506814 12716695045378148756 9423408069263644812 11267796125562047255 5751189913690405488 16558956749343639312 3558285080147321542 9070395863057121121 13370434235170231945 18263798797127023191 17731106145648321074 14107468109969818241 10585112508426289342 9790880651644599989 732210330784094663 634568388200901145 2108522377041373861 6866495854621713653 8258420313083925646 10124479907971700893 12301720283128296499 8234966243525099480 8486128475382428628 18320137698588507526 3357859511238163130 4556758604253834025 8584055815268958279 1158663892733826533 2925909613316011763 14893403021479973703 13909847476090739999 13599907171230035528 2355839043748852973 4652544223355787723 16926980419112895892 3273740487866221730 4271097355781504054 42822908102019335 14530036382852213746 14904492323947680105 18445185611221666903 16422288162919274658 1128205784835766616 10746218171416666928 5547645575029423972 2791688073676801595 14256853536473323588 7016683858369430213 11725865870465198165 6191252799278888502 3061811271569314247 14680483746146402962 6225978325669600254 16725907480333585115 4265504539093680783 9063794104994569286 10368181628577335764 13584197573633603857 6681340691457301063 18023254812335694648 7100110415492925753 447354174933599077 9359939153744929939 15149305099713093343 7640700888362805612 10649396446223040235 18163543072531132064 5625332147544668837 10036975689658967630 16847733178350435483 1934437678141014376 11911376577342975633 18108227481596451525 18042202833963751428 717904628242050315 283851530364770493 4395321833158994740 17021710923360314479 4347539252352495635 7642802328742876312 12521517869500886121 3922916464602856603 849947131062495735 9331008130178208500 13719398757081626759 7995775796153449610 2382444616185460065 10432119653276793217 12727635322963251491 8666374696645219488 2480525354936151311 4124174248732958675 7050628798218792401 14981745746807578620 6084050360687065461 5704298443357765199 3170081243562518201 5392361741532009599 4012933416499699067 16053040612297519495 9706450323019487447 1076452325091093190 8288868869658856411 6511853335466460625 8173245056148675786 16098447130141347763 14576252352388159557 7381358804538630630 13725394302072172938 17304881701731551060 4197565875151408220 11935740719384487802 16076190223551872387 18127862794262851894 3036717940561816351 16406068452176682382 7625974536177673394 6105944625635339492 1619072338554962966 14016048602306309047 11284315837110056711 12522623259505519399 15185109844371025495 17798643643459156855 2730973171747931560 11464073000836059467 9541278790082339514 12976729658845762666 1970750691873869968 4156025382108904013 14717271260800003650 8283148416793423466 1046501007566566617 13502051933987476535 12066869864847398516 8142678613134529587 4915047205906221315 7678745030962930664 15979538573965447690 636354173313160373 13631372462430526777 5509874178828986747 15857220430512726725 327080409523027469 1517218181916803982 2559156583438341978 3649506715304125283 14457769477469202071 9186638427431239798 1135542952404837079 10610391775231613718 4733422361695331036 3665325476880460460 1114226914135480080 2937020114464223661 6369213103740707792 11558554361490024107 8411885779309474758 8384066344385639493 11203922519487421588 9341562805173951950 4390042594333561052 12617662536683563579 5994170747869115571 142172957212596644 2099472034296395094 5036047054094386314 6235024557465634618 11075537557522642378 16184793062091111507 1913211288589797188 1132246730730067543 8024696181375826632 5715445924952123584 6975021828659790621 645871957721947409 4696359154372472518 6530889497286305230 9289414594461967910 17567285884381691269 16920650892245108467 14592051214451294514 5956078295286679593 7621755451232949510 4062084002236794590 12916304040644091011 9748287234596829906 3149958363405602722 9616372325786920759 5210452651775805424 1139843779373048166 572357126581160897 9982015674357905397 10415245368580728078 7881086628497247790 15210898674077666379 5162857425860086083 12671799875780333795 5187422600068975301 4482089510707305575 6949709815403313618 17040159190521478055 3185838726987389939 5685908016068410124 248033304108489347 261201668698320415 3078444200861468475 8379170353378322736 5459586083112271575 16053045797877925548 14540911614661634752 15386617650565350372 8114416609210232618 3628969903732596207 16894579367789334124 7524118458529238499 13242152179272421931 16152036886927824230 13107095526153271127 4669058830337394 3067553143927808068 10605217116976802533 12932533976467400658 1839158692198577242 17549181147315466207 2624464302769651623 11768844872372738578 252
next_genome_id: 10000
next_species_id: 150
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 12, 26], [2, 15, 32], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 13, 28], [9, 5, 21], [10, 8, 23], [11, 8, 25], [12, 7, 27], [13, 7, 29], [14, 7, 31], [15, 6, 33]]
  splits: [[0, 7, 14], [1, 8, 11], [2, 5, 9], [2, 6, 15], [2, 7, 12], [4, 7, 13], [4, 8, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3467678437136551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4721805892783477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1086926730145028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0205370452143256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22850688136476371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6461695318445183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1252190147516143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42304868892966874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3467678437136551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6871073850619548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1086926730145028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0205370452143256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8818418822356562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9054729909839455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1252190147516143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8758496445674425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.415792815576243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19346831850871332, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3603528035497185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7623585019784755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.617816304191899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3467678437136551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4721805892783477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1086926730145028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.249108386687195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0205370452143256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16537413558927577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8670746785865948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8116669169290949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2073352315229826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0596133663764404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8358506394313472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6871073850619548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24850358703889816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3689237173707973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45869246377451756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6461695318445183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3816397664739872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39044170033406733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11937985768655451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3467678437136551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1753563776549638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1086926730145028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5187088252193042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0205370452143256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22850688136476371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6461695318445183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1252190147516143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3591026167469639, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42304868892966874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9108723374579378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3467678437136551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.785744427987919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24408333119853914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.5056501209860533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0205370452143256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16537413558927577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.013645277965199876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1252190147516143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8551757567720786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0596133663764404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3655349582457451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03198366095629129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1505655144601934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7455833617135557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.956199297635922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1356724661730546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4249084824407823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.01752301837742931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.072214539803029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1298652206769768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3655349582457451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37121444237025436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8427634457801454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2793283684841863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0218392414885935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.725257579161567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.281851590881274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18125781374454406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2385629226763404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7640222166461514, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0760323399176962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37121444237025436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1652600074784765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02100082116442814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.956199297635922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8569043657873454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1356724661730546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.725257579161567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0467101889029036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7105784778402358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18125781374454406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9434660784156159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5115730429605678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.996984077581064, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3655349582457451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4364121864258115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37121444237025436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8427634457801454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.956199297635922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1356724661730546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.725257579161567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7202180032745613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12636916017758876, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3655349582457451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37121444237025436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8427634457801454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.956199297635922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4097914194375003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.725257579161567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0665991993911295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3224425194309335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18125781374454406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9489975228144191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1617146368391518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32287720438411216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2352154639263677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9993892575082315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042805501461341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3990122855960442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3655349582457451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.286948551768336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3095815179064483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37121444237025436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.036401970639439035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4604842493048487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8427634457801454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.956199297635922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1356724661730546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.669304556638187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42558997834015533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6165163224395582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18125781374454406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24923372939441035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9445948573357941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9345936757282094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37121444237025436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.430559114130719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8427634457801454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.956199297635922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1356724661730546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15883307082589782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3516845860210815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02041014659807472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7303127399406337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5404567389236699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.493383327492504, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3655349582457451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37121444237025436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4818719316060713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8427634457801454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.956199297635922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7169839762284749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1356724661730546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8705442064364224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.781879235821301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18125781374454406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9260287087970898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5694164222410816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2197424306104607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.047217553460287665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9164600404911208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9817552026080191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9552341368927433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9938583548755819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8323049103899276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6490280485928229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9399516558013797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.985875171714798, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21765614923524712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.112781804971119, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24618818394485542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2736881532138238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3508466625799052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5525214622037429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.515294182975597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0734004276100437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09790020747440736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14900730702657883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8587830009571176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8125665448345709, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9817552026080191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.064987832293901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40969182101229795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.985875171714798, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21765614923524712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1826020682253036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3091306967330578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9817552026080191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8323049103899276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3247839972880697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40969182101229795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7658202127514007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15687293815851253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38260064743206706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.112781804971119, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8534564283531316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.224519454313261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6588439222289146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.810363249024231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8323049103899276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7579562629357051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4079333364869217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4367480047548824, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.054858805727179216, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.112781804971119, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0501126348096448, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4642999746178351, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.298828197882383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21990307450461066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.985875171714798, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21765614923524712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.24789059916228418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.047217553460287665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8963373598075204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9164600404911208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6949505320628967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2197424306104607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6581136074873926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0017637211389443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8349235885143569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21765614923524712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7268867850695632, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.112781804971119, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.529847608941046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5694164222410816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3828023834462537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4069298119219267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2197424306104607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5052651380564818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3180349464109465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4291257524625998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.047217553460287665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7009784699117361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4616794541088047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8510894075363928, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9817552026080191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.70786194611397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18381833410825354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5489917797996338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40969182101229795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.985875171714798, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4680427061136673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.112781804971119, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14900072075181267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3575642456843515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9817552026080191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.881648645116568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2197424306104607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8323049103899276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.012802313809403332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1780997359764842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.985875171714798, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5851049822598797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2212152101730382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9168332122628833, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46471859293488355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1335279389201418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14970206380321843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6524034720088112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6118084784792687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14970206380321843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7878400761353033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3408505333478318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3749257653171207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8805359468830596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.388156603042148, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7037704483627814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.405288505109887, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0230737970184798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5993907421909828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7315283569077262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09737938548658301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8228143661742671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7878400761353033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0187404535880735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9909852223346851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1143936729596515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2460708543175214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.668186243901008, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.388156603042148, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05005886418005723, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9633424657785558, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7508977710299896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6813325142111761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4146040233737916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1580007499339768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34563271141720964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7878400761353033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0187404535880735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3408505333478318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5471414778943531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.594187507547625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4167933616198886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8805359468830596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.388156603042148, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2798714158097733, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20652025411470762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6416886143164222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2682657890809548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.184456092897164, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0249806922698177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.883981689746721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3559161346591572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.836905031223957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49818387507685524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11096548718632882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.277213824209125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1692779849848396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.078568640718929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29800511674388025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2553213065272829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5308152352309772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13432055285487143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6097066324521683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23442815915072313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8828798135358704, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7211184206249452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25264567540576816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7847299954378715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5668850951405209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1507934349994906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8878413414019195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5090996802177368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26908455704085193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4696820255217222, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0437250195303098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8613053672048985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3644825285111295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11016361491683391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8325992133603162, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6018218220540812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7776343894296718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0249806922698177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8969676173793731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46622318230564364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.795344941362919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1225725843880558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1507934349994906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04853393441566611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.464984913419427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0005996966883146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.003832812806983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0437250195303098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882845835564047, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0744871703522496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6197426261580854, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6767549384509208, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11016361491683391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8325992133603162, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5920126410069654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.303895116041132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8828798135358704, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0249806922698177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7225452097529286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46622318230564364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.795344941362919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5668850951405209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1507934349994906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9243554418386993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.464984913419427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0005996966883146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4696820255217222, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0437250195303098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6030678114540227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8335994799137678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5827000951591859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2049569643771303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.276111658976701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9307556735296756, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5323529059188056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8828798135358704, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7200688834003928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32227676497654967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0572986597842198, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48457417455145424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11842585515872583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2631593210072044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0510182012328206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0601769159770843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2970362846907664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7567324092823686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.85448644818944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7741653793119315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8608008576425049, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2863880417862326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6038002168045273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.35219716713598936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6264432826538773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06710413242610894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.390178267110343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6705112413979237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.683523722788095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8637837143604152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7200688834003928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.835935673890064, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1999392377232131, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0674734351708518, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3946958955623863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0397493724755793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48457417455145424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11842585515872583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2631593210072044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0510182012328206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0601769159770843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2970362846907664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2164213529918964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.732673450479366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7704880305610895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8608008576425049, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.378323433406916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.381467975060933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9920492181107858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9985159664115998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06710413242610894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.390178267110343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.299414609178915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3409664702922397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8590207943281625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2790452046382708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0178042495229527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6177602465124363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27489273215590765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.688390228261818, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9660127584956291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8942508817044306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.061158077006879086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3492962669193589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2004562509181258, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0001792045619309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4955894236469978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7060383146910282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6056144899420758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6520183172613385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5307681145585929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9702419639822355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0178042495229527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6177602465124363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27489273215590765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.161975330136896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9660127584956291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8942508817044306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06922309098292707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7323805940213577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5915114741605229, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8611158768483678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4955894236469978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7060383146910282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6056144899420758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5544384501158197, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9263285469352691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5289295608385167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0178042495229527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6177602465124363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1958693288897608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1073512785992361, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9660127584956291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8942508817044306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.061158077006879086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3832503123063087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5915114741605229, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1467061480266427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4955894236469978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7060383146910282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6056144899420758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.6393582319082616, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9263285469352691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2790452046382708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0178042495229527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0500707818641914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27489273215590765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.161975330136896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9660127584956291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8942508817044306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.061158077006879086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7323805940213577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5915114741605229, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0001792045619309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4955894236469978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7060383146910282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6056144899420758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9263285469352691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5479598815183617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6831953837828388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9301124462372972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09419924088238568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.161975330136896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9660127584956291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8942508817044306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15466740267158435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7323805940213577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5915114741605229, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8258517309487485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4955894236469978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7060383146910282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6056144899420758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7770410558835763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9263285469352691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.69124629036287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.301236203176777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6177602465124363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22323395858108272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.161975330136896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9660127584956291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0086847088892252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0170462970710948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7323805940213577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5369555784645055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0001792045619309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17413573442662467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7060383146910282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5601192223336712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4443678054582503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6221492273309583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.144236736348216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4957150981673648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8389115323701475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028021062801693253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3591890620206688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6221492273309583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.069759228890578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2555085720536754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4763175675534165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4957150981673648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9909973783127974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8389115323701475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37046277064363864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4210875385500787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028021062801693253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.248862193828005, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6221492273309583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6063414999603993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7768643724563624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42947529943816104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1408410872818524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6377167311486123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.886220860296029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3008762147807659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8597352732798331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6221492273309583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6369645584725174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8677526363211977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8361160118951269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7768643724563624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4957150981673648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0579798771157725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.115153064206016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5589636033572037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14276994447612823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27238085586150707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6221492273309583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7768643724563624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17825013260723777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4957150981673648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03193865741882501, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4177713169090258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8389115323701475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.629910363389769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1755593108360638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6221492273309583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4107264006520785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4957150981673648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.886796732972107, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8389115323701475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09927895572888658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028021062801693253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3659906948274876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6221492273309583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7768643724563624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4957150981673648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5435352920692225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6780303214917078, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8389115323701475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028021062801693253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7918605087983251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7359490749882258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3839541529921455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.694787547046887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4205539297570646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5074142782190725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7933039070172446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17490707857250642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23850477729803843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8020073295055259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1860270380067566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440927126095702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21375931553152155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4428842694765679, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9555349493679602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7918605087983251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9286670437001141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.242192833409255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0309891540128608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4205539297570646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5474405067054406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2000780981529613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17490707857250642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3002962005786143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8020073295055259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9825455258904934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16434037427942216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5681834584373617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6179612263215675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7918605087983251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8333684310414742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.242192833409255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5458998466216842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0309891540128608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4205539297570646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.242703920983833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7933039070172446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3833610190175538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4325184947332974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8020073295055259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.48363368969132525, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440927126095702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21375931553152155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4428842694765679, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.65304606456215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7918605087983251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761998616931374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.263022212071133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0309891540128608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4205539297570646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5474405067054406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.609341696569303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17490707857250642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.013913823542332, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.912419262614627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.234496951486968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440927126095702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0013233436900250972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4428842694765679, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.026723050797359, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7918605087983251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.242192833409255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5203073479888511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3824597783704523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4205539297570646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5474405067054406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7933039070172446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17490707857250642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.013913823542332, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8020073295055259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440927126095702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21375931553152155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.889793384386742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1169085164752808, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7918605087983251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5491966224263272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7142959292619253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0309891540128608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4205539297570646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.827993236519923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5251056669057516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08290725162055684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.952901999736423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8020073295055259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440927126095702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.010455466089936472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4428842694765679, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6622610795358403, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5659308914519865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.273952031272768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21467756623117512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16073219409356976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.581633743421642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05838832130093996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0446488235919629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40150696323698787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7112884378565334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5260885834223155, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05495199642227863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.276513816969946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3989709960053571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.298060382293446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.43545925612695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1383624544964387, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5659308914519865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9576381304038373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07234407028670575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5294778913292425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.057071892667465596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6873592022794082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0446488235919629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32006417108565444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22583061151889106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05495199642227863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.276513816969946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5871648850386613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4847112296603732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5964487311484822, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.75608023098889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.528569910586816, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5659308914519865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4776968855967396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.290210453335264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5465774606655064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43604757415398865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.581633743421642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0446488235919629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40150696323698787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05495199642227863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.276513816969946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3989709960053571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.298060382293446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.75608023098889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.528569910586816, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5687467959346543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.273952031272768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5294778913292425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.581633743421642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0446488235919629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5242376133601151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5546453866820706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05495199642227863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9848372012283528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3989709960053571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1548941375513961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.75608023098889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3712984503462151, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5659308914519865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.273952031272768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07234407028670575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5294778913292425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0073030665012144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0446488235919629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7216934189620964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05495199642227863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.276513816969946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3989709960053571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41254910520139276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.75608023098889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.528569910586816, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2340113320084634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.273952031272768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07234407028670575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5294778913292425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.581633743421642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18114810186711375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40150696323698787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8485791249751876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5086711766691586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.276513816969946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5024453659510829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.298060382293446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4664095318616788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9524041946110842, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6296927799781326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18872095366489894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3872493747535275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5750154472947588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0864555856566736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.162737785444031, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4082402946661117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8051415124323624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34532374591664117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.026811701716726616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8159947397496736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8007111873147374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1414625229686735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5877014125108858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.002325798333070561, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3780606829736826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9707403838528285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4584474533047974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06981962146464649, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2556578473605342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.021911125843136647, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.555208267839882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9975628169245703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6299449740355033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16576886376816266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4929120503834512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0737700280643998, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35540734446948374, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9182485890152563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0416632517847477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8960758141881118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.030607281183205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25408182127657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35501663438506326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05727751218719446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5626444809024982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.153866210503571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0497016264309744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0809226094743731, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.760923817509096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42362680616402465, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.023554407058270665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4856274475942516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32020205972650695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3312557110537455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.972520859983561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42778273208357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2555390401728584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2862166846468206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7834319333206643, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7300281758318923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7890121051426229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.299998458890245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4722298692558944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33030989562720414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2391271462647768, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3950055603470407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.413455959287482, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3151440910709935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20381890216148857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0634022718998355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9134854861268146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7365554759273958, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2163479750951165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8481091492233928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9261947805158365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1843170093342527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17231130783384263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.068402259368745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8311506846419956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5431443541400829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.01248684304592318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8943586494054987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.45109110636546734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8103085851014283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013536839790813215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7328664294619567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6692713098356894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5024578388703475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3255199879249466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1750241155873996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44899276131051913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.603940300334993, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34848770309438915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7891335685363896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.47432204097696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28213109761834204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0728118861213316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6660114293164336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6420759237757638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5228567303274796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.9392800326217765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.291326598637269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19035022882938313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5691531802530994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3001305037769529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4795351771819447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6546560343377611, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3613211903567848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1627679032998055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0088948459854685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.612483436515144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6460773443905008, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6515085438560555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19085222355863574, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5741599772129719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0405643201023718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4577637044824225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9221505272708108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2897651642461686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7920990973066409, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9187634785445742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5916448395049577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3139933802742734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48813128596775257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2158871260803914, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9229377839017939, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.687708968646918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5357448011081325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4175703993637161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5232766963404178, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.808199324372475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04608590363263168, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.076822709322336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3837483204820451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.483071479294177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.583979649657444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9433867024379756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1014714141121556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.533836787664251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6590690614675208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6289226715047231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3448601470244532, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6453660379299826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26014528708523055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3269840188013446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5610404641051671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6305810149539691, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.004138358238057638, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9376975922540696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.404800241404751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.317030977723565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4610771807747199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.044815705038132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49702170703004955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.046681903632123545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5601996685810093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7727489062876025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8511877730161238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2506558903931817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07003075175268125, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8938583715707336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6198862007976647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.048533195032206544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.818871542899186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10834098632502177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8131135152835138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5262070753936827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.005324068338631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0396202218895687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4735092983801308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9455006954178335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5035132564953502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06590190149877928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7316930606334049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.700649195302449, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1754099405443731, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7888444547648523, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19762191391227035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5459261185986568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35790392960424455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5849738771154012, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.057861286928743594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2752301042491335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9699114570992546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2493811378762452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8909187591350805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4697556052488676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9106675840188507, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8431269633165517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8922401236317379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.235404459984639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.063955051574256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.806152163195998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33392509141636045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.211063483664906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1683111336871586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2911599817282355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.061158077006879086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.397666967798071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9792449657376068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13161464528487343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3736416067683972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41532980369815364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0218965664253576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2945203354904717, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.054869642454900724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0292293003988815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5591011000681245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8796209627003546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8393293520003513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6805598526581387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33392509141636045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.211063483664906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9660127584956291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2911599817282355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7234462667440087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3241773326246573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9792449657376068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3429820254433387, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38234385262575393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41532980369815364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0218965664253576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8431269633165517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.235404459984639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.03602022362129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6231682482591274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5433182859656636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.211063483664906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5576540881242256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9494443246634443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8438311435767916, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.526486898649921, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6201983169244529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6340765474524547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39247408887579005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4486844941448638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0218965664253576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8431269633165517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.235404459984639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9863755197138702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9295376644060152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4834991877266834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.732743142868434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5876249827996447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2911599817282355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.061158077006879086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.810715964331539, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9792449657376068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3429820254433387, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3736416067683972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41532980369815364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0265126577823827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8431269633165517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36590247681739047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.235404459984639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8393293520003513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6177602465124363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33392509141636045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.7018162068759155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9355993747102694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2911599817282355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.061158077006879086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.810715964331539, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9792449657376068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5773838368363085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3736416067683972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6403169145662955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8847482794307422, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.943196554418545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.059830061754858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7772817932555653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.235404459984639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1086686690377143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6177602465124363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33392509141636045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.211063483664906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9253849947311037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2911599817282355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.061158077006879086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.810715964331539, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9792449657376068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3429820254433387, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23649357254788617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41532980369815364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0218965664253576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.522098879479646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8431269633165517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.235404459984639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8393293520003513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6177602465124363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33392509141636045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.211063483664906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7170686003623533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2911599817282355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.061158077006879086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.810715964331539, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9792449657376068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0878671323096187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3736416067683972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41532980369815364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0218965664253576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4895055402391413, enabled: true}
species:
  - id: 94
    best_fitness: 10
    last_improved: 87
    created: 68
    members: [9900, 9901, 9902, 9903, 9904, 9905]
    representative:
      id: 9808
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.35661565089918645, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5662020347143785, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4344466773677536, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4848370058764223, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6549865982391021, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.628172061207245, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.44479105160566057, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.0205370452143256, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.22850688136476371, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6461695318445183, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.154289881805575, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.463714337113803, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9742627545328277, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.42304868892966874, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 99
    best_fitness: 9.309577029812427
    last_improved: 90
    created: 74
    members: [9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914]
    representative:
      id: 9875
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.2565848521465513, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.37121444237025436, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8427634457801454, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.956199297635922, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6241815465178567, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.725257579161567, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.18125781374454406, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.21904565911632923, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.305531690574459, enabled: true}
  - id: 110
    best_fitness: 9.526946440318403
    last_improved: 98
    created: 78
    members: [9915, 9916, 9918, 9919, 9920, 9925]
    representative:
      id: 9876
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7836223484523004, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6900505049097896, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.097555407159237, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5965433768051682, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7774798263665983, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.06326324454705334, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9523453044320596, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.48544247038082045, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.085350662012512, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2419696509404652, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.469223067619061, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0353564712461978, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.050218129780454646, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0998405201775752, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.38018783312950855, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0952990110377898, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1246370492466458, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2549497899457616, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.017547491536733212, enabled: true}
  - id: 111
    best_fitness: 10
    last_improved: 85
    created: 78
    members: [9926, 9927, 9928, 9929]
    representative:
      id: 9831
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7508977710299896, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6813325142111761, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4146040233737916, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.09737938548658301, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2311811577808791, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7878400761353033, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0187404535880735, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2008572354544258, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3749257653171207, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8789119655985775, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.8805359468830596, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.388156603042148, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.2798714158097733, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.20652025411470762, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.16388237386363164, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.184456092897164, enabled: true}
  - id: 114
    best_fitness: 10
    last_improved: 83
    created: 82
    members: [9967, 9971, 9977, 9988]
    representative:
      id: 9833
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4812613925108087, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.663503973808714, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3293660527666497, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9049002845844019, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.07540972638289355, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.051984337149802884, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2654490053516356, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 5.25961958910299, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.89199948132956, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0822518016160663, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.021890143881819257, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.03639584989335641, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5686267221610855, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5311215974141075, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3631904458487072, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4784363087860681, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.06536921939923235, enabled: true}
  - id: 131
    best_fitness: 8.002244892333254
    last_improved: 97
    created: 93
    members: [9930, 9931, 9934]
    representative:
      id: 9896
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.883981689746721, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.01931828407806052, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.872257846636934, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7047336161381963, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6273215082665442, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1376131491194257, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7316728041117277, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.24045658978831078, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1630738559253104, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.014358109579587237, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8586538792121239, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6299602005393071, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3219562027314459, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.06932239785631245, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2709429278573174, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8812255910994475, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 133
    best_fitness: 9.309577029812427
    last_improved: 95
    created: 94
    members: [9935, 9936, 9938, 9949]
    representative:
      id: 9860
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0397493724755793, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.48457417455145424, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.11842585515872583, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0752311756759572, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0510182012328206, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.38054670826257125, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2970362846907664, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6975318369288492, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.5241409559180985, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4312119145096325, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8608008576425049, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.499478151784297, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.08895111944242, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9920492181107858, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9985159664115998, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.06710413242610894, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.390178267110343, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 139
    best_fitness: 4.779515336170058
    last_improved: 98
    created: 97
    members: [9937, 9939, 9940, 9941, 9942, 9943, 9944, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9879
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9263285469352691, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.2790452046382708, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0178042495229527, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6177602465124363, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.27489273215590765, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.161975330136896, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9660127584956291, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8942508817044306, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.061158077006879086, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7323805940213577, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5915114741605229, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0001792045619309, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4955894236469978, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7060383146910282, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6056144899420758, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 142
    best_fitness: 3.324711318062796
    last_improved: 98
    created: 97
    members: [9945, 9946, 9947, 9948, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957]
    representative:
      id: 9816
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6221492273309583, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7768643724563624, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4957150981673648, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.8389115323701475, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.028021062801693253, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 144
    best_fitness: 5.902474650532797
    last_improved: 98
    created: 98
    members: [9958, 9959, 9960, 9961, 9962, 9963]
    representative:
      id: 9820
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5659308914519865, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.273952031272768, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.07234407028670575, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5294778913292425, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.581633743421642, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.0446488235919629, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.40150696323698787, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.05495199642227863, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.276513816969946, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3989709960053571, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.298060382293446, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.75608023098889, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.528569910586816, enabled: true}
  - id: 145
    best_fitness: 9.891592964925328
    last_improved: 98
    created: 98
    members: [9964, 9965, 9966, 9968, 9969, 9970, 9972, 9973, 9974, 9975, 9976, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9989, 9990, 9991, 9992]
    representative:
      id: 9838
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 146
    best_fitness: 1.0333708690884946e-47
    last_improved: 98
    created: 98
    members: [9932, 9933]
    representative:
      id: 9846
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0249806922698177, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7225452097529286, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1277574479689152, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.441240316188856, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.527524931846967, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1507934349994906, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9243554418386993, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1813546602663863, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0005996966883146, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7093946146780195, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0437250195303098, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8613053672048985, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.6057580272829413, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.42271114548401156, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6767549384509208, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.11016361491683391, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8873666445156274, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9801013152850846, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8828798135358704, enabled: true}
  - id: 148
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9917, 9921, 9922, 9923]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2736881532138238, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3508466625799052, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5525214622037429, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.515294182975597, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.0734004276100437, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.09790020747440736, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.14900730702657883, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8587830009571176, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8125665448345709, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 149
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9924]
    representative:
      id: 9924
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9817552026080191, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.70786194611397, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.18381833410825354, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5489917797996338, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.40969182101229795, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.985875171714798, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4680427061136673, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.112781804971119, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.14900072075181267, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3575642456843515, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
champion:
  fitness: 10
  generation: 0
  genome:
    id: 77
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
history:
  - [0, 10, 0.17143361236088395, 1.1339793832812362, 0, 77, 4, 6, 20, 0]
  - [1, 10, 0.15941300876161926, 1.0257908249990082, 0, 100, 5, 6, 20, 0]
  - [2, 10, 0.16456274382605998, 1.0351777042025192, 0, 200, 6, 6, 20, 0]
  - [3, 10, 0.385222817284292, 1.3701325335797854, 0, 300, 6, 6, 20, 0]
  - [4, 10, 0.6592084502761371, 1.7340258877573091, 0, 400, 7, 6, 20, 0]
  - [5, 10, 1.0646857916504238, 2.1129890156043714, 0, 500, 7, 6, 20, 0]
  - [6, 10, 1.10352795144941, 2.4102202339047927, 0, 600, 9, 6, 20, 0]
  - [7, 10, 1.4587871472186402, 2.6235114981503087, 0, 700, 6, 6, 20, 0]
  - [8, 10, 2.086797013763661, 3.053793938407067, 0, 800, 6, 6, 20, 0]
  - [9, 10, 2.1677695019951893, 2.8525801565810154, 0, 900, 6, 6, 20, 0]
  - [10, 10, 1.7751518832801327, 2.5742735252992657, 0, 1000, 7, 6, 20, 0]
  - [11, 10, 2.0910822904285418, 3.1004077914277013, 0, 1100, 4, 6, 20, 0]
  - [12, 10, 2.168787527653643, 3.0631425980735565, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 2.1729599037956735, 2.6960162206373237, 0, 1300, 9, 6, 20.01, 0.01]
  - [14, 10, 2.436872682223402, 2.9565781437373873, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 2.093093214759007, 3.0767008975421835, 0, 1500, 7, 6, 20, 0]
  - [16, 10, 2.5230019168819933, 3.1522828154519504, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 2.1841803901099026, 3.0664537515937345, 0, 1700, 8, 6, 20.01, 0.01]
  - [18, 10, 2.1032299459140567, 3.0738203946235423, 0, 1800, 10, 6, 20, 0]
  - [19, 10, 2.4376882828592183, 3.1937979836152954, 0, 1900, 9, 6, 20, 0]
  - [20, 10, 2.4352881896220704, 3.1453125643879156, 0, 2000, 10, 6, 20, 0]
  - [21, 10, 2.2963066675951236, 3.212161393965553, 0, 2100, 9, 6, 20, 0]
  - [22, 10, 2.298565323792676, 3.1844392723990698, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 2.1465864698601353, 2.951132216839697, 0, 2300, 6, 6, 20.01, 0.01]
  - [24, 10, 2.2357320208237987, 3.0676849409417533, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.6511316002274627, 2.553206991973204, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 2.0132601350914516, 3.015940416349101, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 1.4648429573175112, 2.687480902256405, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 1.064692906700281, 2.1771561251828095, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 1.5995794712123164, 2.526114844647795, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 1.8608572003061712, 2.7510494646987502, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 1.9142501182658151, 2.6576679283218367, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 1.6401593953929299, 2.7705532766059986, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 1.9126964255489696, 2.852700992882719, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 1.345634826554185, 2.4367602230157765, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 1.5621079611091948, 2.5433532041343065, 0, 3500, 9, 6, 20, 0]
  - [36, 10, 1.4944237371562397, 2.445352806645295, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 1.7752613225615155, 2.9826110547447797, 0, 3708, 10, 6, 20, 0]
  - [38, 10, 1.7844507938221088, 3.0357827556996853, 0, 3816, 11, 6, 20, 0]
  - [39, 10, 1.7745026538953246, 2.80376919717938, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 1.637718733632098, 3.0060153261483196, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 1.466082483328407, 2.732536191922799, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 2.094479097991271, 3.1280103162588953, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 2.1958618193869808, 3.2023026567564203, 0, 4300, 10, 6, 20, 0]
  - [44, 10, 1.907341772603638, 2.8691008149649386, 0, 4400, 10, 6, 20.01, 0.01]
  - [45, 10, 1.9358702175652527, 2.9698362266403415, 0, 4500, 9, 6, 20.08, 0.09]
  - [46, 10, 1.7164841307971705, 2.713341944046726, 0, 4600, 9, 6, 20.04, 0.04]
  - [47, 10, 1.5570266009085527, 2.655122055241622, 0, 4700, 7, 6, 20.09, 0.11]
  - [48, 10, 1.6516162911561105, 2.7237272744602494, 0, 4800, 8, 6, 19.96, 0.04]
  - [49, 10, 1.8908139273652345, 2.50241023013826, 0, 4900, 7, 6, 19.96, 0.02]
  - [50, 10, 1.6335405761665547, 2.5544656037104216, 0, 5000, 6, 6, 19.96, 0]
  - [51, 10, 2.0303417996949293, 2.7362616554548027, 0, 5100, 8, 6, 19.94, 0]
  - [52, 10, 1.9855237629711158, 2.6713073928338, 0, 5200, 7, 6, 19.94, 0]
  - [53, 10, 1.762594260883805, 2.6136903133813387, 0, 5300, 9, 6, 19.94, 0]
  - [54, 10, 1.927171343361899, 2.746885037306639, 0, 5400, 10, 6, 19.94, 0]
  - [55, 10, 2.220022301101218, 2.7123739580604025, 0, 5500, 9, 6, 19.96, 0]
  - [56, 10, 2.110967046485984, 2.8632373562394493, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 2.1282564478298935, 2.715432114069024, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 2.267983061089959, 2.9187480696292893, 0, 5818, 10, 6, 20, 0]
  - [59, 10, 2.304725180112527, 2.798661680521929, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 2.0440616298290966, 2.8270361491354152, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 2.060716026351434, 2.662158280576328, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 2.016248808862932, 2.7742038666477216, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 2.0365906325152383, 2.6247335395171887, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 1.9646451593906387, 2.9200549682254042, 0, 6400, 7, 6, 20, 0]
  - [65, 10, 2.0116471003449146, 2.800085897055771, 0, 6500, 8, 6, 20.01, 0.01]
  - [66, 10, 2.2545390058899555, 3.0471208120463444, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 2.2545904776689687, 3.1728834704929074, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 2.0460495536301644, 2.9877604754166005, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 2.3501764358449555, 2.805506351197124, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 2.4450176254887173, 2.9651265217715235, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.732210669763613, 2.773714365281587, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 1.8719248466713652, 2.933968366535991, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 1.8441798320523761, 2.8003109817039307, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.6451326195991813, 2.7204947895864113, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 1.4396603196167037, 2.464733693654916, 0, 7500, 12, 6, 20, 0]
  - [76, 10, 2.2452385247006545, 2.830059126631591, 0, 7600, 12, 6, 20, 0]
  - [77, 10, 1.8852010645225403, 2.7368556078157735, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 1.945519047457598, 2.8240499924209788, 0, 7800, 10, 6, 20, 0]
  - [79, 10, 1.9474294508813244, 2.6252801953792417, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 1.8706482723032443, 2.905079110276119, 0, 8000, 11, 6, 20, 0]
  - [81, 10, 1.5515070146767838, 2.575627664610294, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 1.9449222524334238, 2.503359543784506, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 2.0125040643159324, 2.6851031520150253, 0, 8300, 10, 6, 20.01, 0.01]
  - [84, 10, 2.5682106339574973, 3.2357096145579125, 0, 8400, 9, 6, 20.01, 0.01]
  - [85, 10, 1.9278193167348348, 2.7960861614337262, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 2.4159557252629913, 3.0623164563062844, 0, 8611, 9, 6, 20, 0]
  - [87, 10, 2.277123510456812, 3.162941948075454, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 2.216686398356247, 3.1957150693479965, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 1.991915488274108, 2.9158028831397282, 0, 8927, 11, 6, 20, 0]
  - [90, 10, 2.2071021455064495, 2.9533161255713716, 0, 9012, 9, 6, 20, 0]
  - [91, 10, 1.9806352086584749, 3.0394631382177697, 0, 9117, 8, 6, 20, 0]
  - [92, 10, 1.832111224775469, 2.651576008731215, 0, 9207, 8, 6, 20, 0]
  - [93, 10, 1.502320064929213, 2.704685210388766, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 1.8218078269274176, 3.037059187308218, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 2.242266087910671, 3.083314278586893, 0, 9500, 10, 6, 20.01, 0.01]
  - [96, 10, 1.966577102967799, 2.8302324280161417, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 1.71502381909685, 2.745133970956239, 0, 9700, 13, 6, 20, 0]
  - [98, 10, 1.8796968351152024, 2.9092643781301835, 0, 9800, 15, 6, 20, 0]
# checksum fnv1a64 3c71d12349826b9d
