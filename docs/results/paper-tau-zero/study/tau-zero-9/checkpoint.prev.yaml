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

rng: 777245230311376655 344018158649750296 10924952577930410462 2313014724851268120 18009134144763654264 268477092486722733 9982626457931574 6876235367432472880 17640188573085808620 5908132007399458550 15162063675774509294 10017085408679618483 142248591843057017 7846181694736183995 10297520203800878222 10940183306701119423 5938716087136781952 3056233465953236970 8304148352715083586 16677573889681673013 7777595199378331534 17030210830430987433 4268619367244166762 11456263492971275029 4287383693689015450 10849295604321526010 7536506669401895532 9854481353577415734 16990748714338807446 8704149820441738256 5774688028940725385 7656367946437639391 10488779898693732307 7571925479490637427 12988094632517923178 4187548119000344204 14914751363944289887 6755902640020418656 5894371032187427027 6251206798776712985 1473705993484387730 10273403352658204844 5044415679175368694 10986442551959593448 6329914263897687677 13782082987220586731 10553528293484290185 2744664196909230620 13751528628975300858 9475588772182438848 7568618886288507462 15149818266347622754 17254415453942353907 18363354303155554745 2836660931629694032 10987935287904494901 17649538236708548667 4485165393076914552 18226183491009756398 9729516189240812284 12153697157526178871 10563588072910393963 15006998157405973649 13784255569302701535 1750543931937694845 8639466201638532215 17910454670339612035 17854569068532842475 5892129609180943466 3033438693923812894 1724795697546260816 12588830575958393045 17535821999011186830 1704932827980190172 915313420489794105 11651986891196019456 12045614168567000644 12429032475592534349 1485226265867864248 9448069106798423352 4332864264019742435 3555979441362353384 6763969333798228521 514709514762632477 1489997075410988878 14407611765063481477 9719178707610405293 8683772273403790049 2326177409401568159 10903846242471187652 17888445632350908610 7580735646778211051 13245208067667800853 11828459413316492000 1301499064573985176 11837293842939795869 12099792120224099376 15233025879640538424 13714257246685003210 16837638676470638267 8397941819785588943 9180496703973363085 3623987024155481636 5037749200331155316 9294953290162433952 10052163703108361213 11584053716638583307 89825760366329232 13029873764713317086 9974133057441216974 2169209624373843064 16447093234346429713 4643278913424504543 17361374685758700597 12812342593667395775 14255448581843887971 3384488304348802471 15337228110623466938 1069427425836150281 12456286518395167880 2989648217728903199 11136593338110124246 8235022977893011162 8004077349800758707 8705158171360438745 9881224565211886699 4107999368955627990 17348388977385960118 13319483459003546831 10875695454134750064 13606125099747720337 8399320901001734219 10881934886244811705 14931200812650107660 3555242202186861183 16597149353055410094 2353241675854315480 1963119984817239838 3426045206237971097 16264686979258978123 6363634460640762257 15275505140307876881 12014571260714956948 2293162913203191584 12756832821751658678 5054514882719352219 9701038395444964126 2199377165132842495 9449336448666649374 3162322454680906905 6963364537625631185 4162092834284338102 1804999827422968813 1369662976020719827 4970559453106397670 5563575348857408991 2296049185026150112 5804064960396077436 5028863994609639742 14585641095338612149 17242436998411007844 17153835026169850084 15822188229025424108 11279415111768442637 2927619996715829306 162798637250225309 17178415885223245125 8044487213557852297 17232337941372662442 8383626335042924674 5527377356384985425 17199768111994291426 2175658042162164294 7571606762577378666 2920074035221347168 17615108201021318271 3032147295052844185 1386715578242045457 3343375932689154680 17056047497455290373 13682995168188831166 3281367742309894740 9647618421765025766 3752596380449279764 4139112686701742539 15144130696962237224 7148779009874173214 6624980140326870772 13503536438890494374 13379774468182329862 4313759528207405175 1181951799887764018 1848985700591230284 14168242295296599118 8022875989013566618 14640442093957337967 4690694603371646240 4952715758435105137 16939331818892330312 18271829594536015213 13792382019331581214 2080968932422969325 548538962676828034 2208758789005393876 11498601753326787098 481216318524247801 632702380262507972 13876381041781619286 6852877226329319959 12069107262299673762 12259484797989512639 7874108820934809529 9639081933413646974 14467793981810427239 13554512743260939391 2408132411940961528 5531693275297753309 18346306872361543923 2719204674580152084 6751474574571656052 8454753633188842368 4980054731738104358 1333561947762723953 516003552826126230 5049096774651982297 4809220663757992845 8094027873450849457 2642210931604590634 9891284100926100458 8123912374345702339 3788883856281747575 7043721241108595159 16408622949309797087 13873601006890034333 5344117170542676893 12948753744096836242 13789748171395481319 10332808538512051578 5046760863659530084 5156032462227276799 8184202985549076219 13867066967834384233 12894908980797834111 6334145680435305073 17545815625598398456 12334817978397285351 8473697643145750040 6865177110579509036 2552267764012078222 17378614224117301257 15581237829257935653 8755326004545280084 16816050061462486825 4879786058474137386 15976422766239048425 17693348163539418532 15701545447099618471 13105612585283433435 8954578851830513177 17892845824117726463 17965017148216940918 9692806177911378956 17463436405169231481 15271438202884114400 3646699525670940800 388199693594113621 11654371848370592375 11332260622981968439 17794766606350582763 1535249990424086399 6403506969010892402 779800382749643781 27507814116981418 12316920673742740319 18396152798596176806 528180064027378800 8008793546275847464 7171830421844079061 7217251748425537681 6670598178962852784 9873743179513090202 1855581974943806727 10199181745232094194 13859263124973319075 6837303186959065619 13611358193906948919 14162531858032001928 15253393230777491839 2243698262997720003 112442338459567469 663210765608176210 13924672033727052913 2236056067764257748 15946080664639917931 1245373209855259343 7631301182800825365 10800883353923867464 2865564160751513456 17070333034141241530 4552100200672882218 10004336068121100671 8239025967219371359 1364712188830831316 10191264971749254541 8190883868743542098 7361352329620100545 8146227103608870413 4085576229194514172 11985472519282846342 286952273613874381 13793900361977921731 15911819684969437105 148
next_genome_id: 10000
next_species_id: 103
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 11, 24], [9, 6, 21], [10, 6, 23], [11, 8, 25], [12, 5, 27], [13, 5, 29], [14, 8, 31], [15, 7, 33]]
  splits: [[0, 6, 10], [0, 8, 14], [1, 7, 15], [2, 5, 13], [3, 5, 12], [4, 6, 9], [4, 8, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22812970048054837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20298899109030527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3281041146744428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2860327391211126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8965367026767151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16042349971696956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2268378814031648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06279383536099026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11941096564435782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4246744542102214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2279145125606965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4840745154804758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8787885871556111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.704870274270419, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10311545985368362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7660864481564422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.969286067750606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44415732641488037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5916168306442522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9117273248190088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19283559132508046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16042349971696956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14942698920054143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.047401135390000196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20298899109030527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7397538585541805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5884117342168604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7502877116777269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4840745154804758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9684721640711427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3264712946695896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2720683395846038, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1322864990954074, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4452127264161676, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.129213452573829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.609902112491219, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3774397869003796, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7083688963153842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7345428126236773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2428565780903646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.451312924106588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407697993528189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08018479636224007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08654562527792753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6736608242598779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6433260400271703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6122325765382133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6714063799118212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6641556013738943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12478871960834459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1103626461329067, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11152286936930178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11167377372305051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08450387945556115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03557392293705797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3332084022270084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.260394303184345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1168312273400143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12938515505012577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8914997588654305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1303897247323174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.885329912956279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11579098548768486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4807829879361072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8845810119033845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19370421923542702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25812835204114315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19013506572604472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7660864481564422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.061226524845790276, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.076485717610938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.721456184984928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.003866332976444564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8332504552098206, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5043834114113167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05569472564311059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.523648556291216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08564247428562682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4143286312049788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5995035080452367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6189031266725478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7410869500015796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46790379221209255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6333872829575771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8620634175505686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6332186177585741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1493042560604363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3216537802187845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.284049959964294, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3290109105254927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8441592228223805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.469294545996802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46834620516446246, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4885507938288962, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1906849477787379, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31644207451793005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.966705856250458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3483879355692865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5904291132955818, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16042349971696956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6333872829575771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7533486127983988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2928955778622937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3815693862227594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6804524234052804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1987261015654433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3290109105254927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.528147977434946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46834620516446246, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34809863267742525, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31644207451793005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5451180656416689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.026717153075380917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5945108092167211, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7106755454869838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5043834114113167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6134736804216587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7345428126236773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33749565667102105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4150974257981241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9407697993528189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2901848495804805, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.193728064283388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06160127553388128, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.721456184984928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0227379811106987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0740353772938074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7106755454869838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14749680158499867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7345428126236773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3823668651788052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.451312924106588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2279145125606965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19370421923542702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13676794552003677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0672165105364275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8517476949718408, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8339662268749093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7782937520193101, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030920528947451786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2577045257046985, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7909970584809715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3196254740874187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5043834114113167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8914997588654305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.636619765442267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.040271146912310485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2860166657065992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8845810119033845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25812835204114315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7297283425276104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3043003091539083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4558720979375022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8678138628782973, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0740353772938074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3832151167335563, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16042349971696956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2268378814031648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14749680158499867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28438081896450207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1303897247323174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.270721142597722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2279145125606965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4840745154804758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.704870274270419, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13676794552003677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7660864481564422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7965460687218293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3408448914238154, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2593809021686937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.003866332976444564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3286623725045204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.185338442687406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11941096564435782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.284685176057896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5884117342168604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5891569754423032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.315815751390515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7308021050079787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27126657877124266, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6487566037211658, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.507743148560324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5495938694664178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06634662616587828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5659726911130424, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5043834114113167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3961429483664515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11167377372305051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13273806373266667, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31644207451793005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.721456184984928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1511831162003352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48730059897315814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14749680158499867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.040271146912310485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.474334272470535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6037672585576555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6189031266725478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7812334435220286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8495162265756009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009708585720181295, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7859267033105598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.027123236559311814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.689139084246394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7549812318570344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.150059077160295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9398305750375754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3178110739260592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6618785535434812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06634662616587828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7549993987242102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5043834114113167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4385923358927935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.442749389368049, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7786296285029985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.675456921822234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.030360489117088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18818600310529354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.528147977434946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34472536440730894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4143286312049788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38946112273146705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2413192987423196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4362111383515601, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5451180656416689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9413667810560884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.026717153075380917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16042349971696956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44770136134356103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.027034240441643792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2928955778622937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5884117342168604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.538856338542905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4840745154804758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3290109105254927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46834620516446246, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8402410911197956, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7965460687218293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17217741810399304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5418669085156993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.721456184984928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1511831162003352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0795218330643956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009708204450877111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11902857869416716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20298899109030527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44903779383057596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4669421946785186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5580265276526138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8438629131805524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4143286312049788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5995035080452367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25558403026912857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7410869500015796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8965367026767151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5969489146242845, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35874752814004796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2268378814031648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.185338442687406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.673158639897758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2307701156945634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.106408541760975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2279145125606965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4840745154804758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.704870274270419, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2647765095189351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0654020400334148, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5016621344559011, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44415732641488037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.507743148560324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9117273248190088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15143522881690075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.286252977751038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5043834114113167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8808136561390056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.673158639897758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.820568003238781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7358843074956005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2652700171237337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8161271046105079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.315815751390515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3561359138406155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4143286312049788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07213375648048503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23032674854127144, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15291994326071, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2819795336501303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5451180656416689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4967645654386876, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.026717153075380917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16042349971696956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2268378814031648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.047401135390000196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28125585192708225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8074777407524176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.767557802966563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4840745154804758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.152808796427228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4553473875545274, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45172840730235664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8849181811136715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44415732641488037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6189031266725478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.142300068673947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.30875170307779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5356191139335738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6101716220682274, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22812970048054837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22040683063198527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4550918080488008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20298899109030527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1929405577350227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2493290386380491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14212920882318492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2860327391211126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2582826734311802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6506705887385948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.826161932553771, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8965367026767151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2773675266468923, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005031762199162529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5446076534424664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06165310539874236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0301865467662124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0032535287417064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08813853229611923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2607690939846963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.458680552356054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.093740815924213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4981444183119828, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2006279805508651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0189616027972477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4047596474133626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9049142818669584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3465407947968153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41057816535144376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36424218335219644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8157089881813179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42670961784093525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01389964850269143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1712486294240203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33372162890579204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7783385465170416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.119092907145151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7029142406240825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9370710494128878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6373321678643582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8264813717476703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.139368799192223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.38546188444591, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16813386780287046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3637602547031172, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005031762199162529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08171403495116869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.393064301014966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3821887203208574, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0693449775121221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7908526036348728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5446076534424664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8682233432151961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22665323043497743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0301865467662124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01389964850269143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.037915554553252684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316119495385268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.214600825946461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6373321678643582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44723286776283133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8674743604424251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9833340049162738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11691037893082326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.710442274883816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3637602547031172, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5972732675939874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01389964850269143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316119495385268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8460030683420747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7029142406240825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0586066213679945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6373321678643582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0160494385324654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.965804041517754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8264813717476703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2005996764776508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16813386780287046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8935103260400632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3637602547031172, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8501916497796671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0630002110420715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.477519504343195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14737688913774225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005031762199162529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5514595080634088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2257117285121883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6373321678643582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28724450469431795, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8264813717476703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8236645271721983, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06165310539874236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9750993770106616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01389964850269143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005031762199162529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6373321678643582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13597603091530408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8264813717476703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.691342579903246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45730951361077965, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22844804866556534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0301865467662124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.78302894450405, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01389964850269143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35720509374767895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7029142406240825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5017212903059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6373321678643582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0657909067506917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16813386780287046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0442032842036455, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0656151204837223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2750420264603806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34818925272277224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4541539633957251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.304078435950189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41296923989163004, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42670961784093525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2381286141918817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4675985476360635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19328242375372157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47346939767375806, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6223620100410368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42528251274375706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5105941573327222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3271502264453747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.223593409149753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9786849170846317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9860106619671525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.182656330832146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7873522565012717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42670961784093525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.065057177939761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0056127065817853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7739174693779644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.491284063490237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3316119495385268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8460030683420747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7029142406240825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.286048765850187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.127400255669051, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.55657646562226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8264813717476703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8236645271721983, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.093143237845955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3637602547031172, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0988285055694744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5839822171362402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37763513205470245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4956468142130158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4150709573430416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781652474688073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9374684633950845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42670961784093525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.474635912371292, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902600218264882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11702892964423614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.121545755608785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7013564001341497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24846892436759738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8460030683420747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7029142406240825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.416997283775684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6304070182515376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16817695497568066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0771256203146486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.557199917504667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6940038017738945, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08168856882489711, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.115529435890091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3637602547031172, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.26429989044237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763380171928638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.400194743864461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7793437112414165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1891224219959855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4053788627886927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1455142721151877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.644284352586484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.857947213095306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.802933331439659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.152209715935255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3018535095916333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02823326555112954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.111012552945716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7719415995029312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6841057268663409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9209875807570652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36328151036266887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5973489176580432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15201279104086268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7884808198277322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48726738868664365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5079555541581673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.548999850988006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.953775927616312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8985306533369442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2693501260909394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.400194743864461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7793437112414165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5931341537555621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0217654431090866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4053788627886927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1455142721151877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2855849807823239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0070429575321316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.644284352586484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.857947213095306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1492842142864355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07019110522753116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.728294704430586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02823326555112954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0150461055812734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5799207663736845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8956190939358171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2999685045948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6124029534392235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17476357671947274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3802935391150188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2955253483645753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6762150395113845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.073846493633504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5612737367652691, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0498785401892445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8508634018155514, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6302188897744385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4839034314947588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6566597054501395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634349124935069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3520934920438163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5799207663736845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5931341537555621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3445070766750289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7908508316554161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5973489176580432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7884808198277322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2592765107330117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5079555541581673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.953775927616312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0888248156315092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634349124935069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.400194743864461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7793437112414165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6605457492547042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2893980724999388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4053788627886927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.143562740670107, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2995594100792913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.857947213095306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.802933331439659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21781003697984613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13951802385083678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8359220638674264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02823326555112954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.111012552945716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.013322881606885995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5931341537555621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6505435177560082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22510727877017733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17476357671947274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2855849807823239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2955253483645753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8166056534400175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25057070513738045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2592765107330117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8832814921975511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0498785401892445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.643188289496263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0662781211578112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9412915438526364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0091476582102419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3520934920438163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.716596034879986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5969525221206822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3781628047627819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17476357671947274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6539857192821111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2955253483645753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4481753556259398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2592765107330117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3499052821129656, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5079555541581673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.953775927616312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763380171928638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1373009411963793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5799207663736845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8956190939358171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6505435177560082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6124029534392235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8653890744278236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5973489176580432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2955253483645753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.073846493633504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.644284352586484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0498785401892445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3676974906843133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.152209715935255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1578956926933135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7745418862773167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6566597054501395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5590256306513262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3520934920438163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.287485323857182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5931341537555621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0636580780486813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.143562740670107, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5973489176580432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1700861444686535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.608546607228195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6411484824510234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2592765107330117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5079555541581673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.953775927616312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3262719576059454, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5143799793181298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.26429989044237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763380171928638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3520934920438163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.048491879250526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1891224219959855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9209875807570652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1455142721151877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2915991377008945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22174594904482214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7884808198277322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29998009187615304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5079555541581673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.953775927616312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9307165483288298, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12865055312385038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21826472943034314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3735498789170513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763380171928638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.400194743864461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7793437112414165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1891224219959855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0820126518350115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.873919090287525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1455142721151877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8288406122056795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7884808198277322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5079555541581673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.802933331439659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.889256743226623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1939594755840268, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13951802385083678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.26429989044237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2693501260909394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06329756436228068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9251752751649283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6612748596663268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22510727877017733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1455142721151877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5142546057363573, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46102065505725687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8230285955823073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.644284352586484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.202565536138381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.066235586052951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02823326555112954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.111012552945716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.961511983379023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8956190939358171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6505435177560082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6124029534392235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17476357671947274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5973489176580432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2955253483645753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7139286344341306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.080159570454844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.144461829083629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8832814921975511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0498785401892445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.953775927616312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.238066607970683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9331658638628306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763380171928638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5764408513006873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5799207663736845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1891224219959855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.931230510754537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1801912552537085, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2855849807823239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37193265816298826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.041136134387843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.390903614313439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3826960199241674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.643188289496263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.217726079285662, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04522129533438282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.471512632948886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2693501260909394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.871450299441955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5799207663736845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43562282958872495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22510727877017733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.143562740670107, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2855849807823239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46102065505725687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7017590363615447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45632404935033377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.994674215589662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.857947213095306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.802403790510686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.616529273535332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8584618867121783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.749281603649779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6070117931627087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33533084840771465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4409918289064922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1927928723706347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4537874844843006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.675484452980732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7492052450249425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0783263389568938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32873997335097815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13676794552003677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.183050559666883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4409918289064922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9857631217615505, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2403689581793216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.045689665126709314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.841688004591935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5572482361784871, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4409918289064922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4537874844843006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9263594647408726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8178399262622935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3740747300095588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5261492380943654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8508026073315338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9469884582023766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7228442063624656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4409918289064922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0789529023707412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3065367395505905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5149349362079579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.020517690539652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4409918289064922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8216428022933573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.699200061561288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41480108556762163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4728070963768886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.385957101710488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7000557724252723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4537874844843006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.128869382083291, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.265708134040209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7239651572452463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3106557776861219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0929042371794733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7585863331555084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46205634581448596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.194591556030888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09270955916872736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4537874844843006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.128869382083291, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7122136141665029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0609409256533575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9117273248190088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4180208521325337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7000557724252723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4537874844843006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5165109524553353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.265708134040209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16781684287458254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7447460073452119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31474327379451017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0929042371794733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4284747402044341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8864305649057933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6463662207276526, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6572552131753882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9104556233008463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6909574777958898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.616529273535332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.731704942262216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2926516862666594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7530127059221223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8584618867121783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12176905502478319, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45851773963618925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7659104607732607, enabled: true}
  - id: 9967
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2516089710197564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3385191228826731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6231228565776517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.265708134040209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6939885723536381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36998956316312503, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31474327379451017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0929042371794733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8069387236712103, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6311984998952898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.088908831414088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6178136176369899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8275244758864159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6447178233572781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.614510332194674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18911105992012534, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4724629656825057, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6207233987095556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11566019355799967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4409918289064922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0506226658258093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2014575239237915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8371389381326763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9352362707944022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873816828233414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3065367395505905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02159580255521301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3700741734094275, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3218894791979203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4409918289064922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4719943309116803, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2118040291681034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.616529273535332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1098031661146206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3400480157343955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2861031928896513, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8584618867121783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7889917412443068, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35464749665173034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5812428593117847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9893487165629398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.985726342258988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02159580255521301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9906819233182977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8430908562708312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3694729240902683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07644819789698798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6469317893767247, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09156203686922315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.616529273535332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6319726947983408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030059404380656907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46992487956536777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.739262814896275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.613579305931032, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0929042371794733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8584618867121783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7590081891842668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.045410598515160605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7162553843603197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4308803259446856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7901948246494293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3729186032553358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2781311896495149, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.036856386745856395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7000557724252723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1192126701990481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2262595077952096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6583261213038782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3065367395505905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02159580255521301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3912245669681226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16796066795525672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31474327379451017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2141698984673277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.53786435577196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4409918289064922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1758397870920567, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5993260132413762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5406161478913122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.964659101255231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.193193186137475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0628058473894355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8387623331297804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20737077050456462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5580656173672943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42425711788881876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11586095530705498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02308394066989894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4537874844843006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.616529273535332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6743833369383927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2198569092238944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18799692538815382, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8711879600761078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8102999356920748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8584618867121783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9117273248190088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02759512509927463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4616867948043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4294186885236736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8561547449503708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.363529365350778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45095883331101305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6746824344409417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1443329782809295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4317155859159465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9634525403594973, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1555859219125119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4409918289064922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1864045926829705, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2275572851204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0428993588520932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4009175414886317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.616529273535332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1781339604657184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8350057249890861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4984050685296872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07939646812581724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.449258012658809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09320408186793949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6381631033753223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9619340589186732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2577489767154756, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5542893007328311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45707424389213896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 9979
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6646352873692551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38664486593020253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1005062568148785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18811974448638719, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13024972211262792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8346648682437865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7044497074087186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9187694099604262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7370250790007611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.3000961905793575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.933256379651227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978926328087903, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21728273703994794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9891661242436809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.701163938362017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27736110716091367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8813251011643508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9880984101658752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6979621399614135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30676408467247307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5867321690468577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3967994330484395, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3164086765517051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27294522989715475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5603355562846974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2408729168967665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9182539643239515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1113451544426058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.838462195226632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09202327148640577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.35124582565365126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16949402205389252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7690764706741953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5735479624738056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3342702801293427, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.101029799592398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14822927253759732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.367945435614134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14024574433939635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7671224797182719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.800870455630919, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2342329613868372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11003332250481901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.020800709833361464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10394231608280147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5617741023377091, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12121394749375619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.739443732339362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9644168747996242, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04864629133537657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5964197795888784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.855268376538391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.457897900920447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21462060777935693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0013578524625050825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2691054168078872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9571613124065825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6794372420040311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.191973101590871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8490839811775028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42505289532535206, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7780589193472522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6210487693415674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3241213321198042, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8681371763594004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.026058846378902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.860051963221638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1629301273505703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5014991462539773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.723171847354908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.169757393055111, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5210170848597735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8378160474781193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093932238518704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2268339139502693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2218337494490493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2650022490403576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10245697244405627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4265375499450628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5208259075386557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0665734005701006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.505301601042016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7961447666629514, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3802392582645481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.150972341614815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5349772770622578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1256561103596128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.093791934671184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5958213114897061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.743364069958176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.624518182633429, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7444272932569418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0459060566107685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.037477308336828274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8366801184233892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25977074032767744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4976837871524817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3781751107054697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8772261163126323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4627958764285618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5014562450511728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1899612235975157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8859871983937143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0670408787887187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6467188525191057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8931015454902846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2744740443879975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.481906260831418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.357052250617037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9228917793485235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5652956936550633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2623483683414194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10342338977113186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39288231741085355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2759428917039366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46894401108267825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.605165321528851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4827004946903006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.623421051210928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3243043735312523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5624846621868802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09599190699975724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37108811314113566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8832814921975511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9420554989625036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.622827781986413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.152209715935255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32849558476866253, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6724533293516168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6137918006425429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0869686817173843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5036496539170195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8273594634883605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455059848224554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6124029534392235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3243043735312523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09599190699975724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21466456625650102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050982976616852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.857947213095306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.622827781986413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.152209715935255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32849558476866253, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6724533293516168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39288231741085355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1232411129171043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08880639912531169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3661967528425247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26559358469131145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7289668284248136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3243043735312523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9275453390342483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4994520524291469, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21323292342952738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.857947213095306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.622827781986413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.152209715935255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32849558476866253, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6264545764159958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39288231741085355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0869686817173843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46894401108267825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13646235855107902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3661967528425247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8956190939358171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6124029534392235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3243043735312523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0483311593344937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840033906491268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09599190699975724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37108811314113566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8832814921975511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.857947213095306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.622827781986413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.273936211848591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32849558476866253, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [9900, 9901, 9902, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923]
    representative:
      id: 9805
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.752377318563234, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.46943253818632485, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7189205505324168, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.21180640892654046, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5317968259385886, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5656385551558722, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3281041146744428, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1109563312009301, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3091501523621412, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2860327391211126, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4143286312049788, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.03906754417437752, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.17285326791819677, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3154017664645098, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9336501482118438, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1017746855799206, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8965367026767151, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5461475445831003, enabled: true}
  - id: 93
    best_fitness: 10
    last_improved: 93
    created: 75
    members: [9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939]
    representative:
      id: 9840
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.72567479430165, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5906955648789155, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2920239470457022, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2749706760411603, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8382981948572419, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6318360446323876, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6165571005803546, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3530324975770758, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7975745759869601, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.3383544377421956, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.364295898750469, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3490267146349245, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8100641883239126, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.43633948238329257, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9825510104632669, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5446076534424664, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7480574593835607, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4090005419342087, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.9171677223863655, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3446273979167307, enabled: true}
  - id: 94
    best_fitness: 10
    last_improved: 96
    created: 75
    members: [9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9979, 9980, 9981, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9849
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9442879217713698, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8380234330143668, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.42665643546428705, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.987048913503783, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.6885520634513498, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8956190939358171, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.7309801864116783, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.17985258035720042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.143562740670107, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.9428889622295777, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.09161290020134477, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9508255164998272, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3323423872773368, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6305165585804857, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7821797835990858, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.1455256351668885, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.3466940644570977, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.942047442663949, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7289820986293132, enabled: true}
  - id: 100
    best_fitness: 10
    last_improved: 98
    created: 97
    members: [9903, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978]
    representative:
      id: 9888
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7133828682217621, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6194438672094424, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.061218039852436, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.2106436123405922, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.618102488619199, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.253352689854667, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2072118772683953, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.1114298423032714, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5835523648047178, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7570531779332185, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.12317928719549309, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3834163997270207, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3272390252472076, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.41770404181650705, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.759843737890768, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2098599418790348, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2645403444277169, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4409918289064922, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.168381516914435, enabled: true}
  - id: 101
    best_fitness: 5.035069413491678
    last_improved: 98
    created: 97
    members: [9982]
    representative:
      id: 9896
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.430145405375577, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9414552351801091, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6841915232501252, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3741263660706894, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2689361971721429, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.7946693280325716, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4134160844635786, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.726089589615852, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3314447356819874, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8485066260529475, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.7965283294375345, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.43498469265279693, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1181450122960148, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7015938370674641, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9686362248765449, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.0418031988739758, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.8681678258266685, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.9658026223672866, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.212382254650433, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.81877097341652, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 293
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4232872995923205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640396883822755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3827729501075978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8976292359862408, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4974358313840606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.654856654513353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2780399869193222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8860961623152259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3130072455112727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6826247281527378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012036014738309841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4403512716793248, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7738426821524678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9721743758441967, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8499622691167497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9882995973432109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6141978296607331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6403315948298829, enabled: true}
history:
  - [0, 0.6639776195446514, 0.013083632214861342, 0.09159590274964773, 0, 63, 3, 6, 20, 0]
  - [1, 3.2477109443096475, 0.21553873879704086, 0.5963921992851955, 0, 153, 6, 6, 20, 0]
  - [2, 10, 0.5846979169308671, 1.3302367763007314, 0, 293, 3, 6, 20.01, 0.01]
  - [3, 10, 1.1470267017377032, 1.9736371780231454, 0, 300, 3, 6, 20, 0]
  - [4, 10, 1.6723922243898073, 2.568647364711275, 0, 400, 4, 6, 20, 0]
  - [5, 10, 2.167175693004961, 2.8280499455308603, 0, 500, 4, 6, 20, 0]
  - [6, 10, 2.7292714758970953, 3.118776822656676, 0, 600, 5, 6, 20, 0]
  - [7, 10, 3.037725140529692, 3.191564209952066, 0, 700, 3, 6, 20, 0]
  - [8, 10, 2.2817249373347366, 3.079474310625864, 0, 800, 6, 6, 20, 0]
  - [9, 10, 2.4137377582286392, 2.763649196340873, 0, 900, 7, 6, 20, 0]
  - [10, 10, 2.748267388013903, 3.1103912157864144, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 3.4664725401049363, 3.383078081058972, 0, 1100, 8, 6, 20, 0]
  - [12, 10, 3.1266889614797773, 3.1550291533833428, 0, 1200, 11, 6, 20, 0]
  - [13, 10, 3.1098594708015237, 3.1756724462789583, 0, 1300, 12, 6, 20, 0]
  - [14, 10, 2.477918963833367, 3.0683559333282604, 0, 1400, 9, 6, 20, 0]
  - [15, 10, 3.0612344517808543, 3.3192816115092563, 0, 1515, 11, 6, 20, 0]
  - [16, 10, 3.462718289363943, 3.589341303522418, 0, 1602, 9, 6, 20, 0]
  - [17, 10, 3.3139677230603617, 3.249182378183306, 0, 1700, 10, 6, 20, 0]
  - [18, 10, 3.1328313118035824, 3.5774080860592923, 0, 1800, 11, 6, 20, 0]
  - [19, 10, 3.725834980489767, 3.5348103790151604, 0, 1900, 11, 6, 20, 0]
  - [20, 10, 3.0810735638607074, 3.572768562200359, 0, 2000, 11, 6, 20, 0]
  - [21, 10, 3.848750232137557, 3.5911886160287616, 0, 2100, 9, 6, 20, 0]
  - [22, 10, 3.660965935969594, 3.679101846207209, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 3.3911336254003985, 3.6221631638414964, 0, 2300, 10, 6, 20, 0]
  - [24, 10, 3.9421381998503047, 3.824590349998746, 0, 2400, 10, 6, 20, 0]
  - [25, 10, 3.2611546216327456, 3.60171309320816, 0, 2500, 10, 6, 20, 0]
  - [26, 10, 3.4124630860792498, 3.5841565956258465, 0, 2600, 9, 6, 20, 0]
  - [27, 10, 3.0863023841776633, 3.4339547979357175, 0, 2700, 8, 6, 20.01, 0.01]
  - [28, 10, 3.256010083996592, 3.440413212783109, 0, 2800, 8, 6, 20, 0]
  - [29, 10, 3.146106072015201, 3.3890672066878698, 0, 2900, 9, 6, 20, 0]
  - [30, 10, 3.40571239280572, 3.4084617263538672, 0, 3000, 11, 6, 20, 0]
  - [31, 10, 2.8455214056691123, 3.2777967003820163, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 3.277182784546896, 3.6975251161504583, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 3.2325737542321646, 3.578793417395149, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 3.117551159846132, 3.3417298801051176, 0, 3400, 9, 6, 20, 0]
  - [35, 10, 4.014201484995785, 3.8568112547367774, 0, 3500, 9, 6, 20, 0]
  - [36, 10, 2.7522169344914222, 3.2061610403197047, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 3.2265470016589375, 3.3317098639494835, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 3.4634396114586625, 3.5683477907409604, 0, 3800, 10, 6, 20, 0]
  - [39, 10, 3.113814542560163, 3.6125207353316133, 0, 3900, 8, 6, 20.01, 0.01]
  - [40, 10, 3.7357226849016576, 3.8310537762737815, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 2.8878471779186565, 3.7524081504439732, 0, 4100, 11, 6, 20, 0]
  - [42, 10, 3.7842456115587266, 3.650860291299908, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 3.5780320809547352, 3.7758928316537763, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 2.852945582522575, 3.522226382175774, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 2.978210361778082, 3.5293788589173576, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 3.002043098373992, 3.645155097549237, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 3.221513767895276, 3.7254187230121847, 0, 4700, 10, 6, 20.01, 0.01]
  - [48, 10, 2.743476604957151, 3.2438784725930794, 0, 4800, 9, 6, 20.04, 0.04]
  - [49, 10, 3.0466790640676193, 3.7350475021216143, 0, 4900, 7, 6, 20.04, 0.04]
  - [50, 10, 3.0146240145029264, 3.598132420789166, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 2.5810277820868412, 3.2559803392717375, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 2.98255268694612, 3.4075848618215363, 0, 5200, 7, 6, 20.01, 0.01]
  - [53, 10, 2.661884578517969, 3.351031890910516, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 2.6551457040919706, 3.4065121245843333, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 3.025046824471201, 3.430766495051481, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 3.2407584764202513, 3.359412024827464, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 2.839779427080356, 3.181738239791559, 0, 5708, 6, 6, 20.01, 0.01]
  - [58, 10, 2.844869243040817, 3.367596075281167, 0, 5800, 7, 6, 20.03, 0.03]
  - [59, 10, 2.6176845370733157, 3.213949243098911, 0, 5900, 10, 6, 20, 0]
  - [60, 10, 3.160887049924197, 3.646471116019668, 0, 6000, 10, 6, 20.01, 0.01]
  - [61, 10, 3.262224093343499, 3.5917172227846144, 0, 6100, 7, 6, 20.01, 0.01]
  - [62, 10, 3.1887657226849977, 3.447917604634576, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 2.6857688182673365, 3.1240707279722706, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 2.8393251043498187, 2.974186622810543, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.6968036335647194, 3.014511465847003, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 3.138206105725237, 3.656582619526561, 0, 6606, 8, 6, 20, 0]
  - [67, 10, 2.798246310994446, 3.222046040451694, 0, 6700, 10, 6, 20, 0]
  - [68, 10, 2.3196985175042446, 2.9069651902858227, 0, 6800, 10, 6, 20, 0]
  - [69, 10, 3.125128175470944, 3.4157911804609076, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 2.67166082745018, 3.440334740752317, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 3.145290438331441, 3.425837245060599, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 2.891077667505682, 3.2523472587475237, 0, 7200, 10, 6, 20, 0]
  - [73, 10, 3.740192231389985, 3.63971975269625, 0, 7300, 10, 6, 20, 0]
  - [74, 10, 3.1426263558846266, 3.553589576029673, 0, 7400, 11, 6, 20, 0]
  - [75, 10, 3.2292364386583534, 3.526653712590264, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 3.082171464119253, 3.551420563823769, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 3.515795599045134, 3.541511432143623, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 3.279439014755935, 3.6869390927925068, 0, 7800, 10, 6, 20, 0]
  - [79, 10, 3.5167985418151226, 3.5682784553563156, 0, 7900, 11, 6, 20, 0]
  - [80, 10, 3.1890812288901627, 3.6612989263880884, 0, 8000, 10, 6, 20, 0]
  - [81, 10, 3.2394404102771723, 3.4799230977988977, 0, 8100, 11, 6, 20, 0]
  - [82, 10, 3.693319567514422, 3.793742192012539, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 2.535274309399008, 3.166847746170536, 0, 8300, 10, 6, 20, 0]
  - [84, 10, 2.7289744564942793, 3.249867420894614, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 3.2948410206563996, 3.710088003105464, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 3.1292997981775077, 3.7446765259262516, 0, 8600, 9, 6, 20, 0]
  - [87, 10, 3.209750362696702, 3.7156249778005725, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 2.688389156052119, 3.184141461209204, 0, 8800, 7, 6, 20, 0]
  - [89, 10, 2.6555301080592995, 3.310444528471618, 0, 8900, 5, 6, 20, 0]
  - [90, 10, 3.2412389305013223, 3.4281476414659724, 0, 9000, 5, 6, 20.01, 0.01]
  - [91, 10, 3.0862207721341184, 3.3109548611317945, 0, 9100, 5, 6, 20, 0]
  - [92, 10, 3.385657514565936, 3.753390984099493, 0, 9200, 5, 6, 20, 0]
  - [93, 10, 2.977488924798793, 3.6106426036093655, 0, 9300, 5, 6, 20, 0]
  - [94, 10, 2.1900036983905484, 3.0138100075673773, 0, 9400, 5, 6, 20, 0]
  - [95, 10, 2.7255915874887195, 3.3521311468973938, 0, 9500, 4, 6, 20, 0]
  - [96, 10, 2.624855647997639, 3.506833068836747, 0, 9600, 4, 6, 20, 0]
  - [97, 10, 2.9229057636199087, 3.478844166194154, 0, 9700, 6, 6, 20, 0]
  - [98, 10, 2.5918556214817654, 3.2414310654860743, 0, 9800, 6, 6, 20, 0]
# checksum fnv1a64 06160c4897430dd8
